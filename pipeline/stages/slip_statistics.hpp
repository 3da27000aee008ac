#pragma once
// The slip statistics of one run (issue 11; paper, Figs. 2-3): its slip events on mu(t), each
// with what the layer did through it (duration, drops of mu, h and z-bar), b-bar just before it,
// b-bar's peak in a window around it, when that peak came and whether it is a spike above the
// stick phase's background (gsx::network::event_response); and per run the number of events,
// the fraction with a b-bar spike, the mean friction drop, the correlation of b-bar with the
// slip rate -dmu/dt and the mean normal stress the layer actually carried.
#include <gsx/network/slip_events.hpp>
#include <optional>
#include <vector>

namespace gsx::stages {

// A run's signals, time since the start of shear: the time series and the snapshots' measures
// (network_measures; NaN where a snapshot has no value, e.g. z_bulk without plates).
struct RunSignals {
  std::vector<double> t, mu, thickness, z_mean, normal_stress, shear_displacement;
  std::vector<double> snapshot_t, b_mean;
  std::vector<double> mean_path_length, connected_fraction, snapshot_z_mean, z_bulk, z_load_bearing,
      z_non_rattler;
};

struct SlipStatisticsOptions {
  double min_mu_drop = 0.01;
  // b-bar's peak is sought in [t_start - window, t_end + window] (paper: b-bar peaks within a
  // slip; a snapshot cadence coarser than a slip needs the window to find it at all).
  double window = 0.0;
  // The spike test's background: b-bar's stick snapshots of this long before the slip
  // (network::ResponseOptions::baseline).
  double baseline = 2e-3;
  double spike_sigmas = 3.0;
  int correlation_max_lag = 3;  // in snapshots
};

struct SlipEventStatistics {
  network::SlipEvent event;
  double thickness_change = 0;             // h(t_end) - h(t_start), m (negative: compaction)
  double z_mean_change = 0;                // z-bar(t_end) - z-bar(t_start)
  std::optional<double> b_mean_before;     // the last snapshot at or before t_start
  std::optional<double> b_mean_peak;       // the largest b-bar in the window
  std::optional<double> b_peak_delay;      // t of that peak - t_start, s
  std::optional<double> b_peak_robust_z;   // (peak - stick background) / its robust std
  std::optional<bool> b_peak_above_stick;  // empty: no stick phase before it to test against
};

struct RunSlipStatistics {
  std::vector<SlipEventStatistics> events;
  double peak_above_stick_fraction = 0;  // events with a b-bar spike / events tested (0 if none)
  std::optional<double> mean_mu_drop;
  std::optional<double> b_slip_rate_r;    // largest Pearson r of b-bar with -dmu/dt over lags
  std::optional<double> b_slip_rate_lag;  // its lag, s (positive: b-bar lags the slip rate)
  double mean_normal_stress = 0;          // Pa, over the time series
  double mean_mu = 0;
};

RunSlipStatistics slip_statistics(const RunSignals& signals, const SlipStatisticsOptions& options);

}  // namespace gsx::stages

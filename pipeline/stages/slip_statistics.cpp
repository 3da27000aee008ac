#include "stages/slip_statistics.hpp"

#include <cmath>
#include <gsx/network/event_response.hpp>
#include <numeric>

namespace gsx::stages {
namespace {

double mean(const std::vector<double>& x) {
  return x.empty() ? 0.0 : std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

}  // namespace

RunSlipStatistics slip_statistics(const RunSignals& s, const SlipStatisticsOptions& options) {
  RunSlipStatistics out;
  out.mean_normal_stress = mean(s.normal_stress);
  out.mean_mu = mean(s.mu);
  if (s.t.size() < 2) return out;
  const auto events = network::detect_slip_events(s.t, s.mu, {.min_drop = options.min_mu_drop});
  network::RunResponse response;
  if (s.snapshot_t.size() >= 2) {
    response = network::event_response(events, s.snapshot_t, s.b_mean,
                                       {.direction = network::Direction::kUp,
                                        .window = options.window,
                                        .baseline = options.baseline,
                                        .spike_sigmas = options.spike_sigmas});
  }
  double drops = 0;
  for (std::size_t k = 0; k < events.size(); ++k) {
    const network::SlipEvent& e = events[k];
    SlipEventStatistics row;
    row.event = e;
    row.thickness_change = s.thickness[e.end] - s.thickness[e.start];
    row.z_mean_change = s.z_mean[e.end] - s.z_mean[e.start];
    for (std::size_t q = 0; q < s.snapshot_t.size(); ++q) {
      const double tq = s.snapshot_t[q];
      if (tq <= e.t_start) row.b_mean_before = s.b_mean[q];
      // The peak from the snapshots in the window, whatever the stick phase before it holds.
      if (tq >= e.t_start - options.window && tq <= e.t_end + options.window &&
          (!row.b_mean_peak || s.b_mean[q] > *row.b_mean_peak)) {
        row.b_mean_peak = s.b_mean[q];
        row.b_peak_delay = tq - e.t_start;
      }
    }
    // The spike test needs stick snapshots before the event (event_response gives NaN without).
    if (!response.events.empty() && std::isfinite(response.events[k].background)) {
      const network::EventResponse& r = response.events[k];
      if (std::isfinite(r.noise) && r.noise > 0) {
        row.b_peak_robust_z = (r.peak - r.background) / r.noise;
      }
      row.b_peak_above_stick = r.spike;
    }
    drops += e.drop();
    out.events.push_back(row);
  }
  if (!events.empty()) {
    out.mean_mu_drop = drops / static_cast<double>(events.size());
    out.peak_above_stick_fraction = response.events.empty() ? 0.0 : response.spike_fraction;
  }
  if (s.snapshot_t.size() > static_cast<std::size_t>(2 * options.correlation_max_lag + 3)) {
    const network::CrossCorrelation c = network::slip_rate_correlation(
        s.t, s.mu, s.snapshot_t, s.b_mean, options.correlation_max_lag);
    if (std::isfinite(c.best_r)) {
      out.b_slip_rate_r = c.best_r;
      const double step = (s.snapshot_t.back() - s.snapshot_t.front()) /
                          static_cast<double>(s.snapshot_t.size() - 1);
      out.b_slip_rate_lag = c.best_lag * step;
    }
  }
  return out;
}

}  // namespace gsx::stages

#pragma once
// How a network signal x(t) (b_mean, z_mean, the thickness h, ...) responds to slip events.
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "gsx/network/slip_events.hpp"

namespace gsx::network {

// +1 for signals expected to spike up at slip (b_mean), -1 for those expected to drop (z_mean, h).
enum class Direction : int { kUp = 1, kDown = -1 };

struct ResponseOptions {
  Direction direction = Direction::kUp;
  // The peak is sought in [t_start - window, t_end + window].
  double window = 0.0;
  // The background: the stick samples of the `baseline` before the event's t_start - window,
  // those outside every event's [t_start - window, t_end + window] (at least kMinStickSamples). A
  // layer that slips every few hundred microseconds has stick phases too short to hold a background
  // of their own; the baseline reaches back over several.
  double baseline = std::numeric_limits<double>::infinity();
  // A peak is a spike when it departs from the background, in the expected direction, by more
  // than spike_sigmas robust standard deviations (1.4826 MAD) of the stick samples and by more
  // than min_relative_change of the background.
  double spike_sigmas = 3.0;
  double min_relative_change = 0.0;
};

inline constexpr std::size_t kMinStickSamples = 3;

struct EventResponse {
  double peak = 0.0;  // extreme of x in the window, in the expected direction
  double t_peak = 0.0;
  double background = 0.0;  // median of x over the stick phase before the event
  double noise = 0.0;       // robust std of x over that stick phase
  double ratio = 0.0;       // peak / background
  bool spike = false;
  // x at the end of the window minus the peak: the recovery after a drop (z_mean, h).
  double recovery = 0.0;
};

struct RunResponse {
  std::vector<EventResponse> events{};  // one per slip event (same order)
  std::size_t tested = 0;               // events with a peak and a background
  double spike_fraction = 0.0;          // events with spike == true / tested (0 if none)
};

// x sampled at times tx (strictly increasing, same length as x; std::invalid_argument
// otherwise). An event without samples in its window, or with fewer than kMinStickSamples stick
// samples in its baseline, is not tested: spike = false and NaN values.
RunResponse event_response(std::span<const SlipEvent> events, std::span<const double> tx,
                           std::span<const double> x, const ResponseOptions& options);

struct CrossCorrelation {
  std::vector<double> r{};  // Pearson correlation at lags -max_lag..max_lag (index lag + max_lag)
  int max_lag = 0;
  int best_lag = 0;  // lag of the largest r; positive: x lags behind -dmu/dt
  double best_r = 0.0;
};

// Cross-correlation of -dmu/dt with x on x's time grid: mu (sampled at tmu) is interpolated
// linearly to the times tx, differentiated there (central differences), and correlated with x
// at lags in samples of tx. r at a lag with fewer than 3 overlapping samples is NaN.
CrossCorrelation slip_rate_correlation(std::span<const double> tmu, std::span<const double> mu,
                                       std::span<const double> tx, std::span<const double> x,
                                       int max_lag);

}  // namespace gsx::network

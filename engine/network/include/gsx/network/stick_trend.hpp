#pragma once
// The trend of a signal x(t) over the stick phase, pooled over the sticks of a run: does x rise
// or fall as the next slip approaches (z_mean "decreases during the stick phase")?
#include <cstddef>
#include <cstdint>
#include <span>

#include "gsx/network/resampling.hpp"
#include "gsx/network/slip_events.hpp"

namespace gsx::network {

struct StickTrendOptions {
  std::size_t bootstrap = 1000;  // replicates of the bootstrap over sticks
  std::uint64_t seed = 1;
  double confidence = 0.95;
  std::size_t min_samples_per_stick = 2;  // sticks with fewer samples are left out
};

struct StickTrend {
  double slope = kUndefined;  // change of x per unit phase (over a whole stick)
  Interval band{};            // bootstrap over whole sticks
  std::size_t sticks = 0;     // sticks used
  std::size_t samples = 0;    // samples used
  double mean = kUndefined;   // mean of x over the samples used
};

// The phase of a sample strictly inside the stick between consecutive events e_k, e_k+1 of
// all_events (time order) is phi = (t - e_k.t_end) / (e_k+1.t_start - e_k.t_end); samples inside
// a slip, before the first event or after the last are never used. Fixed effects: x and phi are
// demeaned within each stick (one offset per stick, so that the level of x drifting from cycle to
// cycle does not pass for a trend), slope = sum(phi~ x~) / sum(phi~^2). Samples of one stick are
// correlated, hence the bootstrap resamples whole sticks. t strictly increasing and the same
// length as x (std::invalid_argument otherwise); x finite.
StickTrend stick_trend(std::span<const SlipEvent> all_events, std::span<const double> t,
                       std::span<const double> x, const StickTrendOptions& options);

}  // namespace gsx::network

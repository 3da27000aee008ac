#include "gsx/network/stick_trend.hpp"

#include <vector>

#include "sample_ranges.hpp"
#include "series_checks.hpp"

namespace gsx::network {

StickTrend stick_trend(std::span<const SlipEvent> all_events, std::span<const double> t,
                       std::span<const double> x, const StickTrendOptions& options) {
  detail::check_series(t, x, "stick_trend");
  StickTrend trend;
  // Per stick, the within-stick sums sum(phi~ x~) and sum(phi~^2): a bootstrap replicate is a
  // ratio of their sums weighted by how often each stick is drawn.
  std::vector<double> cross, squares;
  double sum_x = 0.0;
  for (std::size_t k = 0; k + 1 < all_events.size(); ++k) {
    const double lo = all_events[k].t_end, length = all_events[k + 1].t_start - lo;
    const detail::SampleRange r = detail::sample_range(
        detail::after(t, lo), detail::at_or_after(t, all_events[k + 1].t_start));
    if (!(length > 0.0) || r.size() < std::max<std::size_t>(options.min_samples_per_stick, 1))
      continue;
    const double n = static_cast<double>(r.size());
    double phi_mean = 0.0, x_mean = 0.0;
    for (std::size_t i = r.begin; i < r.end; ++i) {
      phi_mean += (t[i] - lo) / length / n;
      x_mean += x[i] / n;
    }
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t i = r.begin; i < r.end; ++i) {
      const double dphi = (t[i] - lo) / length - phi_mean;
      sxy += dphi * (x[i] - x_mean);
      sxx += dphi * dphi;
      sum_x += x[i];
    }
    cross.push_back(sxy);
    squares.push_back(sxx);
    trend.samples += r.size();
  }
  trend.sticks = cross.size();
  if (trend.sticks == 0) return trend;
  trend.mean = sum_x / static_cast<double>(trend.samples);
  const std::vector<double> ones(trend.sticks, 1.0);
  auto slope = [&](std::span<const double> m) {
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t k = 0; k < m.size(); ++k) {
      sxy += m[k] * cross[k];
      sxx += m[k] * squares[k];
    }
    return sxx > 0.0 ? sxy / sxx : kUndefined;
  };
  trend.slope = slope(ones);
  Resampler rng(options.seed);
  std::vector<double> replicates;
  for (std::size_t b = 0; b < options.bootstrap; ++b)
    replicates.push_back(slope(rng.multiplicities(trend.sticks)));
  trend.band = percentile_interval(std::move(replicates), options.confidence);
  return trend;
}

}  // namespace gsx::network

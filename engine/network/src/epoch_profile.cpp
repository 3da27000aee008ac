#include "epoch_profile.hpp"

#include <algorithm>
#include <cmath>

namespace gsx::network::detail {

ProfileStack::ProfileStack(double lo, double hi, double width)
    : lo_(lo),
      width_(width),
      // The 1e-9 keeps a range that is a whole number of bins from gaining one by rounding.
      bins_(static_cast<std::size_t>(std::max(1.0, std::ceil((hi - lo) / width - 1e-9)))),
      columns_(bins_),
      replicates_(bins_) {}

void ProfileStack::add(double t_start, double scale, SampleRange room, double reference,
                       std::span<const double> t, std::span<const double> x) {
  std::vector<double> sum(bins_, 0.0), count(bins_, 0.0);
  const double hi = lo_ + width_ * static_cast<double>(bins_);
  const SampleRange r = sample_range(std::max(at_or_after(t, t_start + lo_ * scale), room.begin),
                                     std::min(after(t, t_start + hi * scale), room.end));
  for (std::size_t i = r.begin; i < r.end; ++i) {
    const double bin = std::floor(((t[i] - t_start) / scale - lo_) / width_);
    if (bin < 0.0 || bin >= static_cast<double>(bins_)) continue;
    sum[static_cast<std::size_t>(bin)] += x[i] - reference;
    count[static_cast<std::size_t>(bin)] += 1.0;
  }
  for (std::size_t b = 0; b < bins_; ++b)
    columns_[b].push_back(count[b] > 0.0 ? sum[b] / count[b] : kUndefined);
}

void ProfileStack::resample(std::span<const double> m) {
  for (std::size_t b = 0; b < bins_; ++b) replicates_[b].push_back(weighted_mean(columns_[b], m));
}

std::vector<ProfilePoint> ProfileStack::points(double confidence) const {
  std::vector<ProfilePoint> out;
  for (std::size_t b = 0; b < bins_; ++b) {
    const std::vector<double>& c = columns_[b];
    const Interval band = percentile_interval(replicates_[b], confidence);
    const auto events = static_cast<std::size_t>(
        std::count_if(c.begin(), c.end(), [](double v) { return !std::isnan(v); }));
    out.push_back({lo_ + width_ * (static_cast<double>(b) + 0.5),
                   weighted_mean(c, std::vector<double>(c.size(), 1.0)), band.lo, band.hi, events});
  }
  return out;
}

}  // namespace gsx::network::detail

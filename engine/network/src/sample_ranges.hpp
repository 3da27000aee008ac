#pragma once
// Index ranges of samples on a strictly increasing time axis, and means weighted by bootstrap
// multiplicities: shared by the event statistics.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "gsx/network/resampling.hpp"

namespace gsx::network::detail {

// First sample with t >= v, and first with t > v.
inline std::size_t at_or_after(std::span<const double> t, double v) {
  return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), v) - t.begin());
}
inline std::size_t after(std::span<const double> t, double v) {
  return static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), v) - t.begin());
}

struct SampleRange {
  std::size_t begin = 0, end = 0;  // samples [begin, end)
  std::size_t size() const { return end - begin; }
};
inline SampleRange sample_range(std::size_t begin, std::size_t end) {
  return {begin, std::max(begin, end)};
}

// sum m v / sum m over the values that are not NaN; NaN when their multiplicities sum to 0.
inline double weighted_mean(std::span<const double> values, std::span<const double> m) {
  double sum = 0.0, weight = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isnan(values[i])) continue;
    sum += m[i] * values[i];
    weight += m[i];
  }
  return weight > 0.0 ? sum / weight : kUndefined;
}

}  // namespace gsx::network::detail

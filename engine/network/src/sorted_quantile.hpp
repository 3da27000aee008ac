#pragma once
// The quantile of sorted values with linear interpolation between order statistics (Hyndman and
// Fan type 7, the default of numpy and R), shared by the snapshot summary's b quantiles and the
// bootstrap intervals. `sorted` non-empty, level in [0, 1].
#include <algorithm>
#include <cmath>
#include <vector>

namespace gsx::network::detail {

inline double sorted_quantile(const std::vector<double>& sorted, double level) {
  const double position = level * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double weight = position - static_cast<double>(below);
  return sorted[below] + weight * (sorted[above] - sorted[below]);
}

}  // namespace gsx::network::detail

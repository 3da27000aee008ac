#include <algorithm>
#include <cmath>

#include "gsx/network/measures.hpp"

namespace gsx::network {

std::vector<double> ccdf_grid() {
  std::vector<double> grid(81);
  for (int k = 0; k <= 80; ++k) grid[k] = std::pow(10.0, -8.0 + k / 10.0);
  return grid;
}

std::vector<double> ccdf(const std::vector<double>& values, const std::vector<double>& grid) {
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> fraction(grid.size(), 0.0);
  if (sorted.empty()) return fraction;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const auto at_least = sorted.end() - std::lower_bound(sorted.begin(), sorted.end(), grid[k]);
    fraction[k] = static_cast<double>(at_least) / static_cast<double>(sorted.size());
  }
  return fraction;
}

}  // namespace gsx::network

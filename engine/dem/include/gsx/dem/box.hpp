#pragma once
// The simulation box. A periodic axis wraps positions into [lo, hi); a non-periodic axis only
// bounds the cell grid (particles outside it are still handled, in the edge cells).
#include <array>
#include <cmath>
#include <cstdint>

#include "gsx/dem/types.hpp"

namespace gsx::dem {

struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
  std::array<bool, 3> periodic{false, false, false};

  Vec3 length() const { return hi - lo; }
  // Wraps x into [lo, hi) on the periodic axes and counts the periods crossed in `image`.
  void wrap(Vec3& x, std::array<std::int32_t, 3>& image) const {
    for (int a = 0; a < 3; ++a) {
      if (!periodic[a] || (x[a] < hi[a] && x[a] >= lo[a])) continue;
      const double l = hi[a] - lo[a];
      const double k = std::floor((x[a] - lo[a]) / l);
      x[a] -= k * l;
      if (x[a] >= hi[a]) x[a] -= l;  // rounding at the upper edge
      if (x[a] < lo[a]) x[a] = lo[a];
      image[a] += static_cast<std::int32_t>(k);
    }
  }
};

// The minimum image of a separation d in a box: d - L round(d / L) on periodic axes (the image
// nearest to zero, |d_a| <= L_a / 2), d itself on the others. Without branches, for the hot pair
// loops; construct it once per loop (it keeps 1 / L). Separations within rounding of half a period
// may go either way, which no pair of a neighbour list meets (its box is wider than two cut-offs
// along a periodic axis).
class PeriodicImage {
 public:
  explicit PeriodicImage(const Box& box) {
    for (int a = 0; a < 3; ++a) {
      period_[a] = box.periodic[a] ? box.hi[a] - box.lo[a] : 0.0;
      inverse_[a] = box.periodic[a] ? 1.0 / period_[a] : 0.0;
    }
  }
  Vec3 operator()(Vec3 d) const {
    // "+ 0.0" turns a shift of -0 into +0, so that d - shift keeps the sign of a zero d.
    for (int a = 0; a < 3; ++a) d[a] -= period_[a] * std::nearbyint(d[a] * inverse_[a]) + 0.0;
    return d;
  }

 private:
  std::array<double, 3> period_{};
  std::array<double, 3> inverse_{};
};

}  // namespace gsx::dem

#pragma once
// The simulation box. A periodic axis wraps positions into [lo, hi); a non-periodic axis only
// bounds the cell grid (particles outside it are still handled, in the edge cells).
#include <array>

#include "gsx/dem/types.hpp"

namespace gsx::dem {

struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
  std::array<bool, 3> periodic{false, false, false};

  Vec3 length() const { return hi - lo; }
  // The minimum-image of a separation d (|d_a| < L_a on periodic axes).
  Vec3 minimum_image(Vec3 d) const {
    for (int a = 0; a < 3; ++a) {
      if (!periodic[a]) continue;
      const double l = hi[a] - lo[a];
      if (d[a] > 0.5 * l) {
        d[a] -= l;
      } else if (d[a] < -0.5 * l) {
        d[a] += l;
      }
    }
    return d;
  }
};

}  // namespace gsx::dem

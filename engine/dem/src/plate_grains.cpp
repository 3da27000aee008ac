#include "gsx/dem/plate_grains.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gsx/dem/packing_random.hpp"

namespace gsx::dem {

SpherePacking make_plate_grains(const PlateGrainLayout& layout) {
  if (!(layout.length_x > 0.0)) throw std::invalid_argument("plate.length_x: must be > 0");
  if (!(layout.depth_z > 0.0)) throw std::invalid_argument("plate.depth_z: must be > 0");
  if (!(layout.d_min > 0.0)) throw std::invalid_argument("plate.d_min: must be > 0");
  if (!(layout.d_max >= layout.d_min)) throw std::invalid_argument("plate.d_max: must be >= d_min");
  if (layout.spacing < 0.0) throw std::invalid_argument("plate.spacing: must be >= 0");
  const double spacing =
      layout.spacing > 0.0 ? layout.spacing : 0.5 * (layout.d_min + layout.d_max);
  const int nx = std::max(1, static_cast<int>(std::lround(layout.length_x / spacing)));
  const double dx = layout.length_x / nx;
  // Rows from z = d_max/2 to depth_z - d_max/2: no plate grain reaches a z wall, and the gap
  // left at each wall (< d_max/2 - d_min/2) is narrower than a gouge grain.
  const double span_z = std::max(0.0, layout.depth_z - layout.d_max);
  const int nz = 1 + static_cast<int>(std::lround(span_z / spacing));
  const double dz = nz > 1 ? span_z / (nz - 1) : 0.0;
  const double z0 = nz > 1 ? 0.5 * layout.d_max : 0.5 * layout.depth_z;
  PackingRandom random(layout.seed);
  SpherePacking grains;
  grains.positions.reserve(static_cast<std::size_t>(nx) * nz);
  grains.radii.reserve(static_cast<std::size_t>(nx) * nz);
  for (int i = 0; i < nx; ++i) {
    for (int k = 0; k < nz; ++k) {
      grains.positions.emplace_back((i + 0.5) * dx, layout.y, z0 + k * dz);
      grains.radii.push_back(0.5 * random.uniform(layout.d_min, layout.d_max));
    }
  }
  return grains;
}

}  // namespace gsx::dem

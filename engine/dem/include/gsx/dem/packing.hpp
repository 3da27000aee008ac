#pragma once
// The packing generator: N non-overlapping spheres with diameters uniform in [d_min, d_max],
// placed by random sequential addition in a box. The result is loose (solid fraction well below
// the ~0.38 at which random sequential addition jams) and meant to be compressed by consolidation.
// Deterministic from the seed on every platform (see packing_random.hpp).
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gsx::dem {

struct PackingParams {
  std::size_t count = 0;
  double d_min = 90e-6;                          // m
  double d_max = 150e-6;                         // m
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();  // box corners, m
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
  // A periodic axis lets spheres cross its faces (minimum image); on the others every sphere
  // lies entirely inside [lo, hi].
  std::array<bool, 3> periodic{false, false, false};
  std::uint64_t seed = 1;
  std::size_t max_attempts_per_sphere = 100000;
};

struct SpherePacking {
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> radii;
};

// The largest solid fraction generate_packing accepts; denser requests fail fast with advice
// instead of searching for minutes.
inline constexpr double kMaxLooseSolidFraction = 0.3;

// Diameters are drawn first, in order, then each sphere is placed at the first random position
// that overlaps none placed before; finally the spheres are ordered by position (cells of d_max,
// y slowest, x fastest) for memory locality in the force loops. Throws std::invalid_argument naming
// the offending field, or std::runtime_error when a sphere finds no place within
// max_attempts_per_sphere.
SpherePacking generate_packing(const PackingParams& params);

// Expected volume of one sphere whose diameter is uniform in [d_min, d_max]: pi/6 E[d^3].
double mean_sphere_volume(double d_min, double d_max);

}  // namespace gsx::dem

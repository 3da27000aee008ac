#include "gsx/dem/packing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "gsx/dem/packing_random.hpp"

namespace gsx::dem {
namespace {

void validate(const PackingParams& p) {
  if (p.count == 0) throw std::invalid_argument("packing.count: must be > 0");
  if (!(p.d_min > 0.0)) throw std::invalid_argument("packing.d_min: must be > 0");
  if (!(p.d_max >= p.d_min)) throw std::invalid_argument("packing.d_max: must be >= d_min");
  for (int a = 0; a < 3; ++a) {
    if (!(p.hi[a] - p.lo[a] >= p.d_max)) {
      throw std::invalid_argument("packing.box: extent along axis " + std::to_string(a) +
                                  " must be at least d_max");
    }
  }
  const Eigen::Vector3d extent = p.hi - p.lo;
  const double fraction = static_cast<double>(p.count) * mean_sphere_volume(p.d_min, p.d_max) /
                          (extent[0] * extent[1] * extent[2]);
  if (fraction > kMaxLooseSolidFraction) {
    throw std::invalid_argument("packing.count: " + std::to_string(p.count) +
                                " spheres fill the box to a solid fraction of " +
                                std::to_string(fraction) + ", above the " +
                                std::to_string(kMaxLooseSolidFraction) +
                                " random placement can reach; make the box larger");
  }
}

// A uniform grid of cells at least d_max wide, so overlapping spheres sit in adjacent cells.
class CellGrid {
 public:
  explicit CellGrid(const PackingParams& p) : p_(p) {
    for (int a = 0; a < 3; ++a) {
      n_[a] = std::max(1, static_cast<int>(std::floor((p.hi[a] - p.lo[a]) / p.d_max)));
      width_[a] = (p.hi[a] - p.lo[a]) / n_[a];
    }
    cells_.resize(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]);
  }

  void insert(const Eigen::Vector3d& x, std::size_t id) { cells_[index(cell_of(x))].push_back(id); }

  // True if a sphere of radius r at x overlaps any inserted sphere.
  bool overlaps(const Eigen::Vector3d& x, double r, const SpherePacking& s) const {
    const std::array<int, 3> c = cell_of(x);
    std::array<std::vector<int>, 3> range;
    for (int a = 0; a < 3; ++a) range[a] = neighbour_cells(a, c[a]);
    for (int i : range[0]) {
      for (int j : range[1]) {
        for (int k : range[2]) {
          for (std::size_t id : cells_[index({i, j, k})]) {
            const double reach = r + s.radii[id];
            if (separation(x, s.positions[id]).squaredNorm() < reach * reach) return true;
          }
        }
      }
    }
    return false;
  }

 private:
  std::array<int, 3> cell_of(const Eigen::Vector3d& x) const {
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a) {
      c[a] = std::clamp(static_cast<int>(std::floor((x[a] - p_.lo[a]) / width_[a])), 0, n_[a] - 1);
    }
    return c;
  }
  std::size_t index(const std::array<int, 3>& c) const {
    return (static_cast<std::size_t>(c[0]) * n_[1] + c[1]) * n_[2] + c[2];
  }
  // Cells c-1..c+1 along axis a, wrapped on periodic axes, each listed once.
  std::vector<int> neighbour_cells(int a, int c) const {
    std::vector<int> out;
    for (int d = -1; d <= 1; ++d) {
      int m = c + d;
      if (p_.periodic[a]) m = (m + n_[a]) % n_[a];
      if (m < 0 || m >= n_[a] || std::find(out.begin(), out.end(), m) != out.end()) continue;
      out.push_back(m);
    }
    return out;
  }
  Eigen::Vector3d separation(const Eigen::Vector3d& x, const Eigen::Vector3d& y) const {
    Eigen::Vector3d d = x - y;
    for (int a = 0; a < 3; ++a) {
      if (!p_.periodic[a]) continue;
      const double length = p_.hi[a] - p_.lo[a];
      d[a] -= length * std::round(d[a] / length);
    }
    return d;
  }

  const PackingParams& p_;
  std::array<int, 3> n_{};
  std::array<double, 3> width_{};
  std::vector<std::vector<std::size_t>> cells_;
};

// Reorders the spheres by cells d_max wide, y slowest and x fastest, so that spheres which touch
// have nearby indices: the force loops then read their partners from cache instead of from all
// over memory. y slowest keeps the order good under shear, which moves whole y-bands along x.
void sort_by_cells(const PackingParams& p, SpherePacking& s) {
  const auto cell = [&p](const Eigen::Vector3d& x, int a) {
    return static_cast<long long>(std::floor((x[a] - p.lo[a]) / p.d_max));
  };
  std::vector<std::size_t> order(s.positions.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<std::array<long long, 3>> key(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    key[i] = {cell(s.positions[i], 1), cell(s.positions[i], 2), cell(s.positions[i], 0)};
  }
  std::stable_sort(order.begin(), order.end(),
                   [&key](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  SpherePacking sorted;
  sorted.positions.reserve(order.size());
  sorted.radii.reserve(order.size());
  for (std::size_t i : order) {
    sorted.positions.push_back(s.positions[i]);
    sorted.radii.push_back(s.radii[i]);
  }
  s = std::move(sorted);
}

}  // namespace

double mean_sphere_volume(double d_min, double d_max) {
  // E[d^3] for d uniform in [d_min, d_max] is (d_max^4 - d_min^4) / (4 (d_max - d_min)).
  const double mean_cube = d_max > d_min
                               ? (std::pow(d_max, 4) - std::pow(d_min, 4)) / (4.0 * (d_max - d_min))
                               : d_min * d_min * d_min;
  return std::numbers::pi / 6.0 * mean_cube;
}

SpherePacking generate_packing(const PackingParams& params) {
  validate(params);
  PackingRandom random(params.seed);
  SpherePacking packing;
  packing.radii.reserve(params.count);
  for (std::size_t i = 0; i < params.count; ++i) {
    packing.radii.push_back(0.5 * random.uniform(params.d_min, params.d_max));
  }
  packing.positions.reserve(params.count);
  CellGrid grid(params);
  for (std::size_t i = 0; i < params.count; ++i) {
    const double r = packing.radii[i];
    bool placed = false;
    for (std::size_t attempt = 0; attempt < params.max_attempts_per_sphere && !placed; ++attempt) {
      Eigen::Vector3d x;
      for (int a = 0; a < 3; ++a) {
        const double margin = params.periodic[a] ? 0.0 : r;
        x[a] = random.uniform(params.lo[a] + margin, params.hi[a] - margin);
      }
      if (grid.overlaps(x, r, packing)) continue;
      grid.insert(x, i);
      packing.positions.push_back(x);
      placed = true;
    }
    if (!placed) {
      throw std::runtime_error("packing: sphere " + std::to_string(i) + " of " +
                               std::to_string(params.count) + " found no free place in " +
                               std::to_string(params.max_attempts_per_sphere) +
                               " attempts; make the box larger");
    }
  }
  sort_by_cells(params, packing);
  return packing;
}

}  // namespace gsx::dem

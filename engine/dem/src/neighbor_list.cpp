#include "gsx/dem/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace gsx::dem {
namespace {

struct Grid {
  std::array<int, 3> n{1, 1, 1};
  Vec3 width = Vec3::Ones();
  int cell_of(const Vec3& x, const Box& box) const {
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a) {
      const double f = std::floor((x[a] - box.lo[a]) / width[a]);
      c[a] = f < 0 ? 0 : (f >= n[a] ? n[a] - 1 : static_cast<int>(f));
    }
    return (c[2] * n[1] + c[1]) * n[0] + c[0];
  }
};

Grid make_grid(const Box& box, double cell_size, std::size_t particles) {
  Grid g;
  const double limit = 4.0 * static_cast<double>(particles) + 64.0;
  double size = cell_size;
  for (;;) {
    double total = 1;
    for (int a = 0; a < 3; ++a) {
      const double l = box.hi[a] - box.lo[a];
      g.n[a] = std::max(1, static_cast<int>(std::floor(l / size)));
      g.width[a] = l / g.n[a];
      total *= g.n[a];
    }
    if (total <= limit) return g;
    size *= 2;
  }
}

// The distinct neighbouring cell coordinates of c along one axis (1 to 3 of them).
int axis_neighbors(int c, int n, bool periodic, std::array<int, 3>& out) {
  int count = 0;
  for (int d = -1; d <= 1; ++d) {
    int k = c + d;
    if (periodic) {
      k = (k + n) % n;
    } else if (k < 0 || k >= n) {
      continue;
    }
    bool seen = false;
    for (int m = 0; m < count; ++m) seen = seen || out[m] == k;
    if (!seen) out[count++] = k;
  }
  return count;
}

}  // namespace

void NeighborList::build(const Particles& particles, const Box& box, double skin, int threads) {
  const std::size_t n = particles.size();
  skin_ = skin;
  double r_max = 0;
  for (double r : particles.radius) r_max = std::max(r_max, r);
  const Grid grid = make_grid(box, 2 * r_max + skin, n);
  const int cells = grid.n[0] * grid.n[1] * grid.n[2];

  // Bin the particles (counting sort, ascending id within a cell).
  particle_cell_.resize(n);
  cell_begin_.assign(static_cast<std::size_t>(cells) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    particle_cell_[i] = grid.cell_of(particles.position[i], box);
    ++cell_begin_[particle_cell_[i] + 1];
  }
  for (int c = 0; c < cells; ++c) cell_begin_[c + 1] += cell_begin_[c];
  cell_particles_.resize(n);
  count_.assign(static_cast<std::size_t>(cells), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int c = particle_cell_[i];
    cell_particles_[cell_begin_[c] + count_[c]++] = static_cast<std::int32_t>(i);
  }

  // Two passes over the same candidates: count, then fill; each particle's block is then sorted.
  pair_begin_.assign(n + 1, 0);
  const PeriodicImage minimum_image(box);
  const auto visit = [&](std::size_t i, auto&& emit) {
    const int ci = particle_cell_[i];
    const int cx = ci % grid.n[0];
    const int cy = (ci / grid.n[0]) % grid.n[1];
    const int cz = ci / (grid.n[0] * grid.n[1]);
    std::array<int, 3> nx{}, ny{}, nz{};
    const int kx = axis_neighbors(cx, grid.n[0], box.periodic[0], nx);
    const int ky = axis_neighbors(cy, grid.n[1], box.periodic[1], ny);
    const int kz = axis_neighbors(cz, grid.n[2], box.periodic[2], nz);
    const Vec3& xi = particles.position[i];
    const double ri = particles.radius[i] + skin;
    const std::int32_t bi = particles.body[i];
    for (int a = 0; a < kz; ++a) {
      for (int b = 0; b < ky; ++b) {
        for (int c = 0; c < kx; ++c) {
          const int cell = (nz[a] * grid.n[1] + ny[b]) * grid.n[0] + nx[c];
          for (int s = cell_begin_[cell]; s < cell_begin_[cell + 1]; ++s) {
            const std::int32_t j = cell_particles_[s];
            if (j <= static_cast<std::int32_t>(i)) continue;
            if (bi >= 0 && particles.body[j] == bi) continue;
            const Vec3 d = minimum_image(particles.position[j] - xi);
            const double cut = ri + particles.radius[j];
            if (d.squaredNorm() < cut * cut) emit(j);
          }
        }
      }
    }
  };
  const long long count = static_cast<long long>(n);
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads) if (count >= 512)
  for (long long i = 0; i < count; ++i) {
    std::int32_t k = 0;
    visit(static_cast<std::size_t>(i), [&](std::int32_t) { ++k; });
    pair_begin_[i + 1] = k;
  }
  for (std::size_t i = 0; i < n; ++i) pair_begin_[i + 1] += pair_begin_[i];
  const std::size_t pairs = static_cast<std::size_t>(pair_begin_[n]);
  first_.resize(pairs);
  second_.resize(pairs);
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads) if (count >= 512)
  for (long long i = 0; i < count; ++i) {
    std::int32_t k = pair_begin_[i];
    visit(static_cast<std::size_t>(i), [&](std::int32_t j) { second_[k++] = j; });
    std::sort(second_.begin() + pair_begin_[i], second_.begin() + pair_begin_[i + 1]);
    std::fill(first_.begin() + pair_begin_[i], first_.begin() + pair_begin_[i + 1],
              static_cast<std::int32_t>(i));
  }

  position_at_build_ = particles.position;
  ++builds_;
}

}  // namespace gsx::dem

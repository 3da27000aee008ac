// The cell + Verlet list against brute force, with periodic axes and body exclusions.
#include "gsx/dem/neighbor_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

namespace gsx::dem {
namespace {

Particles random_particles(std::size_t n, const Box& box, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Particles p;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 x;
    for (int a = 0; a < 3; ++a) x[a] = box.lo[a] + u(rng) * (box.hi[a] - box.lo[a]);
    p.position.push_back(x);
    p.radius.push_back(0.045 + 0.03 * u(rng));
    p.body.push_back(i % 17 == 0 ? 0 : (i % 19 == 0 ? 1 : -1));
  }
  return p;
}

std::vector<std::pair<int, int>> brute_force(const Particles& p, const Box& box, double skin) {
  std::vector<std::pair<int, int>> out;
  const PeriodicImage minimum_image(box);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (p.body[i] >= 0 && p.body[i] == p.body[j]) continue;
      const double cut = p.radius[i] + p.radius[j] + skin;
      if (minimum_image(p.position[j] - p.position[i]).norm() < cut) {
        out.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
    }
  }
  return out;
}

void expect_matches_brute_force(const Box& box, std::size_t n, int threads) {
  const Particles p = random_particles(n, box, 7);
  NeighborList list;
  const double skin = 0.02;
  list.build(p, box, skin, threads);
  std::vector<std::pair<int, int>> got;
  for (std::size_t q = 0; q < list.pair_count(); ++q)
    got.emplace_back(list.first()[q], list.second()[q]);
  EXPECT_EQ(got, brute_force(p, box, skin));  // same pairs, same (i, j) order
  // pair_begin: particle i's pairs (i, j) are [pair_begin[i], pair_begin[i + 1]); the force
  // sum's order (ascending partner id) relies on it and on the (i, j) order above.
  ASSERT_EQ(list.pair_begin().size(), p.size() + 1);
  EXPECT_EQ(list.pair_begin().front(), 0);
  EXPECT_EQ(static_cast<std::size_t>(list.pair_begin().back()), list.pair_count());
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int q = list.pair_begin()[i]; q < list.pair_begin()[i + 1]; ++q)
      EXPECT_EQ(list.first()[q], static_cast<int>(i));
  }
}

TEST(NeighborList, MatchesBruteForceWithPeriodicX) {
  Box box{{0, 0, 0}, {2.0, 1.0, 0.7}, {true, false, false}};
  expect_matches_brute_force(box, 900, 1);
  expect_matches_brute_force(box, 900, 2);
}

TEST(NeighborList, MatchesBruteForceFullyPeriodicAndClosed) {
  expect_matches_brute_force(Box{{-1, -1, -1}, {1, 1, 1}, {true, true, true}}, 1500, 2);
  expect_matches_brute_force(Box{{-1, -1, -1}, {1, 1, 1}, {false, false, false}}, 1500, 2);
}

TEST(NeighborList, FewCellsAlongAPeriodicAxisCountEachPairOnce) {
  // 2 cells along x: the stencil must not visit a cell twice.
  expect_matches_brute_force(Box{{0, 0, 0}, {0.45, 1.0, 1.0}, {true, false, false}}, 300, 1);
}

TEST(NeighborList, ParticlesOutsideAClosedBoxAreStillFound) {
  Box box{{0, 0, 0}, {1, 1, 1}, {false, false, false}};
  Particles p = random_particles(200, box, 3);
  p.position[5] = {1.2, 0.5, 0.5};
  p.position[6] = {1.25, 0.52, 0.5};
  NeighborList list;
  list.build(p, box, 0.02, 1);
  EXPECT_EQ(list.pair_count(), brute_force(p, box, 0.02).size());
}

bool needs_rebuild(const NeighborList& list, const Particles& p, const Box& box) {
  double largest = 0;
  const PeriodicImage minimum_image(box);
  if (list.builds() > 0) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      largest = std::max(largest, list.squared_displacement(i, p.position[i], minimum_image));
    }
  }
  return list.needs_rebuild(largest, p.size());
}

TEST(NeighborList, RebuildCriterionIsHalfTheSkinWithWrap) {
  Box box{{0, 0, 0}, {2.0, 1.0, 1.0}, {true, false, false}};
  Particles p = random_particles(50, box, 11);
  NeighborList list;
  EXPECT_TRUE(needs_rebuild(list, p, box));
  list.build(p, box, 0.02, 1);
  EXPECT_FALSE(needs_rebuild(list, p, box));
  p.position[3].y() += 0.0099;
  EXPECT_FALSE(needs_rebuild(list, p, box));
  p.position[3].y() += 0.0002;
  EXPECT_TRUE(needs_rebuild(list, p, box));
  // A wrap across x is not a displacement.
  list.build(p, box, 0.02, 1);
  p.position[4].x() += (p.position[4].x() < 1.0 ? 2.0 : -2.0) + 0.001;
  EXPECT_FALSE(needs_rebuild(list, p, box));
}

}  // namespace
}  // namespace gsx::dem

// ForceSplit: the blocks cover the particles in order, the incoming pairs are exactly those that
// cross into a sum block, and the shares move toward the measured speed of each thread.
#include "gsx/dem/force_split.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace gsx::dem {
namespace {

// A row of 200 touching spheres along x: pair (i, i + 1) only.
NeighborList row_list() {
  Particles p;
  for (int i = 0; i < 200; ++i) {
    p.position.emplace_back(1.0 * i, 0.0, 0.0);
    p.radius.push_back(0.5);
    p.body.push_back(-1);
  }
  Box box;
  box.lo = Vec3(-1, -1, -1);
  box.hi = Vec3(201, 1, 1);
  NeighborList list;
  list.build(p, box, 0.1, 1);
  return list;
}

void expect_blocks_cover(const ForceSplit& split, int team, std::size_t n) {
  EXPECT_EQ(split.eval_begin(0), 0u);
  EXPECT_EQ(split.sum_begin(0), 0u);
  EXPECT_EQ(split.eval_end(team - 1), n);
  EXPECT_EQ(split.sum_end(team - 1), n);
  for (int t = 0; t + 1 < team; ++t) {
    EXPECT_EQ(split.eval_end(t), split.eval_begin(t + 1));
    EXPECT_EQ(split.sum_end(t), split.sum_begin(t + 1));
  }
}

TEST(ForceSplit, EqualBlocksAndTheirIncomingPairs) {
  const NeighborList list = row_list();
  ASSERT_EQ(list.pair_count(), 199u);
  ForceSplit split;
  EXPECT_TRUE(split.due(3));
  split.split(list, 3);
  EXPECT_FALSE(split.due(3));
  EXPECT_TRUE(split.due(2));
  expect_blocks_cover(split, 3, 200);
  // Work estimate: pairs + particles, so about 400 / 3 each.
  EXPECT_NEAR(static_cast<double>(split.eval_end(0)), 200.0 / 3, 1.0);
  EXPECT_TRUE(split.incoming(0).empty());
  for (int t = 1; t < 3; ++t) {
    // The one pair (b - 1, b) that crosses into the block starting at b.
    const std::size_t b = split.sum_begin(t);
    ASSERT_EQ(split.incoming(t).size(), 1u);
    const std::int32_t q = split.incoming(t)[0];
    EXPECT_EQ(list.first()[static_cast<std::size_t>(q)], static_cast<std::int32_t>(b - 1));
    EXPECT_EQ(list.second()[static_cast<std::size_t>(q)], static_cast<std::int32_t>(b));
  }
}

TEST(ForceSplit, SharesFollowTheMeasuredTime) {
  const NeighborList list = row_list();
  ForceSplit split;
  split.split(list, 2);
  const std::size_t equal = split.eval_end(0);
  // Thread 0 takes three times as long to evaluate as thread 1; both sum equally fast.
  for (int step = 0; step < ForceSplit::kStepsPerSplit; ++step) {
    split.record(0, 3e-3, 1e-3);
    split.record(1, 1e-3, 1e-3);
  }
  EXPECT_TRUE(split.due(2));
  split.split(list, 2);
  expect_blocks_cover(split, 2, 200);
  // Speeds 1/6 and 1/2 per share-second: halfway from 1/2 to 1/4 is 3/8 for thread 0.
  EXPECT_NEAR(static_cast<double>(split.eval_end(0)), 200.0 * 3 / 8, 1.0);
  EXPECT_LT(split.eval_end(0), equal);
  EXPECT_EQ(split.sum_end(0), equal);
  // The list changed: the shares stay, the blocks are placed again.
  split.invalidate();
  EXPECT_TRUE(split.due(2));
  split.split(list, 2);  // nothing recorded since: shares kept
  EXPECT_NEAR(static_cast<double>(split.eval_end(0)), 200.0 * 3 / 8, 1.0);
}

TEST(ForceSplit, ADescheduledThreadKeepsAQuarterShare) {
  const NeighborList list = row_list();
  ForceSplit split;
  split.split(list, 2);
  for (int round = 0; round < 10; ++round) {
    for (int step = 0; step < ForceSplit::kStepsPerSplit; ++step) {
      split.record(0, 1.0, 1e-3);
      split.record(1, 1e-6, 1e-3);
    }
    split.split(list, 2);
  }
  EXPECT_NEAR(static_cast<double>(split.eval_end(0)), 200.0 * 0.125, 1.5);
}

}  // namespace
}  // namespace gsx::dem

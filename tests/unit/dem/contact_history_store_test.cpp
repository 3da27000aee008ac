// The contacts' tangential history across neighbour-list rebuilds: a pair in both lists keeps its
// history under its new index, a pair new to the list starts untouched, a pair gone is dropped;
// entries enumerate touching pairs and walls in (i, j) order; restored entries are checked.
#include "gsx/dem/contact_history_store.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace gsx::dem {
namespace {

// Four particles on a line, 1 apart, radius 0.45 (skin 0.2 lists neighbours within 1.1).
Particles line_of_four() {
  Particles p;
  for (int i = 0; i < 4; ++i) {
    p.position.push_back(Vec3(i, 0, 0));
    p.radius.push_back(0.45);
    p.body.push_back(-1);
  }
  return p;
}

const Box kBox{{-1, -1, -1}, {5, 1, 1}, {false, false, false}};

std::size_t pair_index(const NeighborList& list, int i, int j) {
  for (std::size_t q = 0; q < list.pair_count(); ++q) {
    if (list.first()[q] == i && list.second()[q] == j) return q;
  }
  ADD_FAILURE() << "no pair (" << i << ", " << j << ")";
  return 0;
}

TEST(ContactHistoryStore, HandsTheHistoryOverByPairNotByIndex) {
  Particles p = line_of_four();
  NeighborList list;
  ContactHistoryStore store;
  store.reset_walls(p.size(), 1);
  store.keep_for_hand_over(list);
  list.build(p, kBox, 0.2, 1);
  store.hand_over(list, 1);
  ASSERT_EQ(list.pair_count(), 3u);  // (0,1) (1,2) (2,3)
  const std::size_t q12 = pair_index(list, 1, 2);
  const std::size_t q23 = pair_index(list, 2, 3);
  store.pair_xi()[q12] = Vec3(1, 2, 3);
  store.pair_touching()[q12] = 1;
  store.pair_xi()[q23] = Vec3(4, 5, 6);
  store.pair_touching()[q23] = 1;
  store.wall_xi()[3] = Vec3(7, 8, 9);  // particle 3, wall 0
  store.wall_touching()[3] = 1;

  // Particle 0 moves next to 2: (0, 2) enters the list before (1, 2), shifting its index; (2, 3)
  // leaves it when 3 moves away.
  p.position[0] = Vec3(1.5, 0.5, 0);
  p.position[3] = Vec3(4.5, 0, 0);
  store.keep_for_hand_over(list);
  list.build(p, kBox, 0.2, 1);
  store.hand_over(list, 1);

  const std::vector<ContactHistoryEntry> entries = store.entries(list);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].i, 1);
  EXPECT_EQ(entries[0].j, 2);
  EXPECT_EQ(entries[0].xi, Vec3(1, 2, 3));
  EXPECT_EQ(entries[1].i, 3);
  EXPECT_EQ(entries[1].j, wall_partner(0));
  EXPECT_EQ(entries[1].xi, Vec3(7, 8, 9));
  EXPECT_NE(pair_index(list, 1, 2), q12);
  EXPECT_FALSE(store.pair_touches(pair_index(list, 0, 2)));
}

TEST(ContactHistoryStore, RestoresEntriesOntoANewListAndRefusesStrangers) {
  const Particles p = line_of_four();
  NeighborList list;
  list.build(p, kBox, 0.2, 1);
  ContactHistoryStore store;
  store.reset_walls(p.size(), 2);
  store.keep_for_hand_over(NeighborList{});
  store.hand_over(list, 1);
  const std::vector<ContactHistoryEntry> saved{{0, 1, Vec3(1, 0, 0)},
                                               {2, wall_partner(1), Vec3(0, 1, 0)}};
  store.set_pending(saved);
  store.apply_pending(list, p.size());
  const std::vector<ContactHistoryEntry> entries = store.entries(list);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].xi, saved[0].xi);
  EXPECT_EQ(entries[1].j, saved[1].j);

  store.set_pending(std::vector<ContactHistoryEntry>{{0, 3, Vec3::Zero()}});
  EXPECT_THROW(store.apply_pending(list, p.size()), ConfigError);  // not neighbours
  store.set_pending(std::vector<ContactHistoryEntry>{{1, wall_partner(2), Vec3::Zero()}});
  EXPECT_THROW(store.apply_pending(list, p.size()), ConfigError);  // no wall 2
  store.set_pending(std::vector<ContactHistoryEntry>{{4, 0, Vec3::Zero()}});
  EXPECT_THROW(store.apply_pending(list, p.size()), ConfigError);  // no particle 4
}

}  // namespace
}  // namespace gsx::dem

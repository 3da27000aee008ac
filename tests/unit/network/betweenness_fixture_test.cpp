// Exact betweenness of the fixture contact networks against BGL, to 1e-12 relative, and the same
// bits for 1 and 2 threads. The 7996-node network runs in the "slow" executable
// (betweenness_fixture_large_test.cpp) through the same check.
#include <gtest/gtest.h>

#include "fixture_against_bgl.hpp"

namespace gsx::network {
namespace {

TEST(BetweennessFixture, Slab1999MatchesBgl) {
  testing::expect_matches_bgl("slab_N1999.contacts.csv", 1999, 4998);
}

}  // namespace
}  // namespace gsx::network

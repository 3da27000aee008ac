// The 7996-particle fixture network (the paper's N) against BGL: slow, skipped under sanitizers.
#include "fixture_against_bgl.hpp"

namespace gsx::network {
namespace {

TEST(BetweennessFixture, Slab7996MatchesBgl) {
  testing::expect_matches_bgl("slab_N7996.contacts.csv", 7996, 19990);
}

}  // namespace
}  // namespace gsx::network

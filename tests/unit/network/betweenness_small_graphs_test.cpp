// Exact betweenness on graphs whose values are derived by hand (normalisation: unordered pairs,
// divided by (N-1)(N-2)/2, as networkx normalized=True).
#include <gtest/gtest.h>

#include "graph_builders.hpp"
#include "gsx/network/betweenness.hpp"

namespace gsx::network {
namespace {

using testing::graph_of;

void expect_b(const Betweenness& result, const std::vector<double>& expected) {
  ASSERT_EQ(result.b.size(), expected.size());
  for (std::size_t v = 0; v < expected.size(); ++v)
    EXPECT_NEAR(result.b[v], expected[v], 1e-15) << "node " << v;
}

TEST(BetweennessSmallGraphs, PathOfFive) {
  // Node k of a path of n lies between k (n-1-k) unordered pairs: 0, 3, 4, 3, 0 over 6 pairs.
  expect_b(exact_betweenness(graph_of(5, testing::path_edges(5))),
           {0.0, 3.0 / 6.0, 4.0 / 6.0, 3.0 / 6.0, 0.0});
}

TEST(BetweennessSmallGraphs, StarCentreScoresOne) {
  expect_b(exact_betweenness(graph_of(6, testing::star_edges(6))), {1.0, 0, 0, 0, 0, 0});
}

TEST(BetweennessSmallGraphs, OddCycle) {
  // C5: each node is the middle of exactly one pair at distance 2; 6 pairs of others.
  const std::vector<double> expected(5, 1.0 / 6.0);
  expect_b(exact_betweenness(graph_of(5, testing::cycle_edges(5))), expected);
}

TEST(BetweennessSmallGraphs, EvenCycle) {
  // C6: one pair at distance 2 (weight 1) plus two opposite pairs with two geodesics each
  // (weight 1/2 each): 2 over 10 pairs.
  const std::vector<double> expected(6, 0.2);
  expect_b(exact_betweenness(graph_of(6, testing::cycle_edges(6))), expected);
}

TEST(BetweennessSmallGraphs, CompleteGraphIsZero) {
  expect_b(exact_betweenness(graph_of(7, testing::complete_edges(7))), std::vector<double>(7, 0.0));
}

TEST(BetweennessSmallGraphs, Grid3x3) {
  // Centre: two straight pairs (1 each), two corner diagonals (4 of 6 geodesics), eight edge
  // middles to the far corners (2 of 3), four neighbouring middles (1 of 2): 32/3 of 28 pairs.
  // Corner (0,0): between its two neighbours (1 of 2), each neighbour and the far corner beyond
  // the other (1 of 3, twice), and the two other diagonal corners (1 of 6): 4/3.
  // Every pair at distance d puts total weight d - 1 on interior nodes, and the 36 pairs sum to
  // 72 hops, so the unnormalised b sum to 36 and each edge middle holds (36 - 32/3 - 16/3)/4 = 5.
  const Betweenness result = exact_betweenness(graph_of(9, testing::grid_edges(3, 3)));
  const double c = 4.0 / 3.0 / 28.0;
  const double m = 5.0 / 28.0;
  expect_b(result, {c, m, c, m, (32.0 / 3.0) / 28.0, m, c, m, c});
}

TEST(BetweennessSmallGraphs, DisconnectedPathsCountAllNodes) {
  // Two paths of 3 (0-1-2, 3-4-5): each middle lies between one pair; N = 6 gives 10 pairs.
  testing::Edges e = testing::path_edges(3);
  for (const auto& edge : testing::path_edges(3, 3)) e.push_back(edge);
  expect_b(exact_betweenness(graph_of(6, e)), {0, 0.1, 0, 0, 0.1, 0});
}

TEST(BetweennessSmallGraphs, IsolatedNodesScoreZeroAndCountInN) {
  // Path 0-1-2 plus isolated 3 and 4: the middle lies between one pair of the 6.
  const Betweenness result = exact_betweenness(graph_of(5, testing::path_edges(3)));
  expect_b(result, {0, 1.0 / 6.0, 0, 0, 0});
  EXPECT_EQ(result.reachable_pairs, 6u);
  EXPECT_EQ(result.path_length_sum, 8u);
  EXPECT_DOUBLE_EQ(result.mean_path_length(), 8.0 / 6.0);
}

TEST(BetweennessSmallGraphs, FewerThanThreeNodes) {
  expect_b(exact_betweenness(graph_of(2, {{0, 1}})), {0, 0});
  expect_b(exact_betweenness(graph_of(0, {})), {});
}

}  // namespace
}  // namespace gsx::network

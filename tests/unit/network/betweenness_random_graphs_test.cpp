// Exact betweenness against the definition (brute force) and against BGL on random graphs
// (dense, sparse with isolated nodes, larger than one batch of sources), for 1 and 2 threads.
#include <gtest/gtest.h>

#include <boost/graph/betweenness_centrality.hpp>

#include "brute_force_betweenness.hpp"
#include "graph_builders.hpp"
#include "gsx/network/betweenness.hpp"
#include "gsx/network/bgl_graph.hpp"

namespace gsx::network {
namespace {

std::vector<double> bgl_betweenness(const ContactGraph& g) {
  const BglGraph bgl = to_bgl(g);
  std::vector<double> centrality(g.node_count(), 0.0);
  boost::brandes_betweenness_centrality(
      bgl, boost::make_iterator_property_map(centrality.begin(), get(boost::vertex_index, bgl)));
  const double n = static_cast<double>(g.node_count());
  for (double& c : centrality) c /= (n - 1.0) * (n - 2.0);
  return centrality;
}

struct RandomCase {
  NodeId n;
  double p;
  std::uint64_t seed;
};

class BetweennessRandomGraphs : public ::testing::TestWithParam<RandomCase> {};

TEST_P(BetweennessRandomGraphs, MatchesDefinitionAndBgl) {
  const auto [n, p, seed] = GetParam();
  const ContactGraph g = testing::graph_of(n, testing::random_edges(n, p, seed));
  const std::vector<double> reference = testing::brute_force_betweenness(g);
  const std::vector<double> bgl = bgl_betweenness(g);
  const Betweenness one = exact_betweenness(g, {.threads = 1});
  const Betweenness two = exact_betweenness(g, {.threads = 2});
  ASSERT_EQ(one.b.size(), n);
  for (NodeId v = 0; v < n; ++v) {
    const double scale = std::max(reference[v], 1e-300);
    EXPECT_LE(std::abs(one.b[v] - reference[v]), 1e-12 * scale + 1e-300) << "node " << v;
    EXPECT_LE(std::abs(one.b[v] - bgl[v]), 1e-12 * scale + 1e-300) << "node " << v;
    EXPECT_EQ(one.b[v], two.b[v]) << "node " << v << ": thread count changed the bits";
  }
  EXPECT_EQ(one.path_length_sum, two.path_length_sum);
}

INSTANTIATE_TEST_SUITE_P(Graphs, BetweennessRandomGraphs,
                         ::testing::Values(RandomCase{40, 0.3, 1}, RandomCase{60, 0.05, 2},
                                           RandomCase{80, 0.03, 3}, RandomCase{120, 0.04, 4},
                                           RandomCase{9, 0.5, 5}));

// A chain of 60 diamonds has 2^60 geodesics end to end: path counts pass 2^53, where double sums
// stop being exact and the kernel must fall back to its order-independent sweep.
TEST(BetweennessDiamondChain, HugePathCountsMatchDefinitionAndThreadCounts) {
  constexpr NodeId kDiamonds = 60;
  testing::Edges e;
  const NodeId hubs = kDiamonds + 1;
  for (NodeId i = 0; i < kDiamonds; ++i) {
    for (NodeId side = 0; side < 2; ++side) {
      const NodeId middle = hubs + 2 * i + side;
      e.emplace_back(i, middle);
      e.emplace_back(middle, i + 1);
    }
  }
  const ContactGraph g = testing::graph_of(hubs + 2 * kDiamonds, e);
  const std::vector<double> reference = testing::brute_force_betweenness(g);
  const Betweenness one = exact_betweenness(g, {.threads = 1});
  const Betweenness two = exact_betweenness(g, {.threads = 2});
  for (NodeId v = 0; v < g.node_count(); ++v) {
    EXPECT_NEAR(one.b[v], reference[v], 1e-12 * reference[v]) << "node " << v;
    EXPECT_EQ(one.b[v], two.b[v]) << "node " << v;
  }
}

TEST(BetweennessGrid, MatchesDefinition) {
  const ContactGraph g = testing::graph_of(35, testing::grid_edges(5, 7));
  const std::vector<double> reference = testing::brute_force_betweenness(g);
  const Betweenness result = exact_betweenness(g);
  for (NodeId v = 0; v < 35; ++v) EXPECT_NEAR(result.b[v], reference[v], 1e-14) << "node " << v;
}

}  // namespace
}  // namespace gsx::network

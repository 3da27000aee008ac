// Exact betweenness of the 1999-particle fixture contact network against BGL, to 1e-12
// relative, and the same bits for 1 and 2 threads.
#include <gtest/gtest.h>

#include <boost/graph/betweenness_centrality.hpp>

#include "graph_builders.hpp"
#include "gsx/network/betweenness.hpp"
#include "gsx/network/bgl_graph.hpp"

namespace gsx::network {
namespace {

TEST(BetweennessFixture, Slab1999MatchesBgl) {
  const ContactGraph g = testing::fixture_graph("slab_N1999.contacts.csv", 1999);
  ASSERT_EQ(g.edge_count(), 4998u);
  const BglGraph bgl = to_bgl(g);
  std::vector<double> centrality(g.node_count(), 0.0);
  boost::brandes_betweenness_centrality(
      bgl, boost::make_iterator_property_map(centrality.begin(), get(boost::vertex_index, bgl)));
  const Betweenness one = exact_betweenness(g, {.threads = 1});
  const Betweenness two = exact_betweenness(g, {.threads = 2});
  const double pairs = 1998.0 * 1997.0;
  double worst = 0.0;
  for (NodeId v = 0; v < g.node_count(); ++v) {
    const double expected = centrality[v] / pairs;
    if (expected == 0.0) {
      EXPECT_EQ(one.b[v], 0.0) << "node " << v;
    } else {
      worst = std::max(worst, std::abs(one.b[v] - expected) / expected);
    }
    EXPECT_EQ(one.b[v], two.b[v]) << "node " << v;
  }
  EXPECT_LE(worst, 1e-12);
}

}  // namespace
}  // namespace gsx::network

#pragma once
// Exact betweenness of a fixture network against BGL's brandes_betweenness_centrality, to
// 1e-12 relative per node (exact zeros must match exactly), and 1 vs 2 threads bit for bit.
#include <gtest/gtest.h>

#include <boost/graph/betweenness_centrality.hpp>
#include <cmath>
#include <string>

#include "graph_builders.hpp"
#include "gsx/network/betweenness.hpp"
#include "gsx/network/bgl_graph.hpp"

namespace gsx::network::testing {

inline void expect_matches_bgl(const std::string& name, std::size_t n, std::size_t contacts) {
  const ContactGraph g = fixture_graph(name, n);
  ASSERT_EQ(g.edge_count(), contacts);
  const BglGraph bgl = to_bgl(g);
  std::vector<double> centrality(g.node_count(), 0.0);
  boost::brandes_betweenness_centrality(
      bgl, boost::make_iterator_property_map(centrality.begin(), get(boost::vertex_index, bgl)));
  const Betweenness one = exact_betweenness(g, {.threads = 1});
  const Betweenness two = exact_betweenness(g, {.threads = 2});
  const double pairs = static_cast<double>(n - 1) * static_cast<double>(n - 2);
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

}  // namespace gsx::network::testing

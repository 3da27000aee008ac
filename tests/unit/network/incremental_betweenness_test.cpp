// Incremental betweenness over a series of graphs gives the same bits as from scratch.
#include "gsx/network/incremental_betweenness.hpp"

#include <gtest/gtest.h>

#include <random>

#include "graph_builders.hpp"

namespace gsx::network {
namespace {

// Edges of g with `removed` random contacts dropped and `added` random new ones between
// nodes at most two hops apart (as in a sheared packing, where contacts open and close locally).
testing::Edges perturbed(const ContactGraph& g, int removed, int added, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  testing::Edges edges;
  for (NodeId v = 0; v < g.node_count(); ++v)
    for (NodeId w : g.neighbours(v))
      if (v < w) edges.emplace_back(v, w);
  for (int k = 0; k < removed && !edges.empty(); ++k) {
    edges.erase(edges.begin() + static_cast<std::ptrdiff_t>(rng() % edges.size()));
  }
  for (int k = 0; k < added;) {
    const auto v = static_cast<NodeId>(rng() % g.node_count());
    if (g.degree(v) == 0) continue;
    const NodeId mid = g.neighbours(v)[rng() % g.degree(v)];
    const NodeId w = g.neighbours(mid)[rng() % g.degree(mid)];
    if (w == v) continue;
    edges.emplace_back(v, w);
    ++k;
  }
  return edges;
}

void expect_same_bits(const Betweenness& a, const Betweenness& b) {
  ASSERT_EQ(a.b.size(), b.b.size());
  for (std::size_t v = 0; v < a.b.size(); ++v) ASSERT_EQ(a.b[v], b.b[v]) << "node " << v;
  EXPECT_EQ(a.path_length_sum, b.path_length_sum);
  EXPECT_EQ(a.reachable_pairs, b.reachable_pairs);
}

TEST(IncrementalBetweenness, SeriesOfSmallChangesMatchesScratchBitForBit) {
  ContactGraph g = testing::fixture_graph("slab_N1999.contacts.csv", 1999);
  IncrementalBetweenness incremental({.betweenness = {.threads = 2}, .max_affected_fraction = 1.0});
  expect_same_bits(incremental.update(g), exact_betweenness(g));
  EXPECT_TRUE(incremental.last_update().from_scratch);
  std::size_t incremental_steps = 0;
  for (std::uint64_t step = 0; step < 3; ++step) {
    g = testing::graph_of(1999, perturbed(g, 1, 1, step));
    const Betweenness& b = incremental.update(g);
    expect_same_bits(b, exact_betweenness(g, {.threads = 1}));
    // One removed, one added (unless the addition repeats an existing contact).
    EXPECT_GE(incremental.last_update().changed_contacts, 1u);
    EXPECT_LE(incremental.last_update().changed_contacts, 2u);
    if (!incremental.last_update().from_scratch) {
      ++incremental_steps;
      EXPECT_LT(incremental.last_update().affected_sources, g.node_count());
    }
  }
  EXPECT_EQ(incremental_steps, 3u);
}

TEST(IncrementalBetweenness, ContactBetweenEquidistantNodesAffectsFewSources) {
  // A cycle of 8 gains the chord 0-2: node 1 sees 0 and 2 at distance 1 and node 5 at
  // distance 3, so only the other 6 sources are recomputed.
  testing::Edges e = testing::cycle_edges(8);
  IncrementalBetweenness incremental({.max_affected_fraction = 1.0});
  incremental.update(testing::graph_of(8, e));
  e.emplace_back(0, 2);
  const ContactGraph chorded = testing::graph_of(8, e);
  expect_same_bits(incremental.update(chorded), exact_betweenness(chorded));
  EXPECT_FALSE(incremental.last_update().from_scratch);
  EXPECT_EQ(incremental.last_update().affected_sources, 6u);
}

TEST(IncrementalBetweenness, ManyChangesFallBackToScratch) {
  ContactGraph g = testing::fixture_graph("slab_N1999.contacts.csv", 1999);
  IncrementalBetweenness incremental;  // default max_affected_fraction
  incremental.update(g);
  g = testing::graph_of(1999, perturbed(g, 200, 200, 7));
  expect_same_bits(incremental.update(g), exact_betweenness(g));
  EXPECT_TRUE(incremental.last_update().from_scratch);
}

TEST(IncrementalBetweenness, UnchangedGraphRecomputesNothing) {
  const ContactGraph g = testing::graph_of(30, testing::grid_edges(5, 6));
  IncrementalBetweenness incremental;
  incremental.update(g);
  expect_same_bits(incremental.update(g), exact_betweenness(g));
  EXPECT_FALSE(incremental.last_update().from_scratch);
  EXPECT_EQ(incremental.last_update().affected_sources, 0u);
}

}  // namespace
}  // namespace gsx::network

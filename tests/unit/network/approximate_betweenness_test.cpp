// Sampled-source betweenness stays within its stated Hoeffding bound.
#include "gsx/network/approximate_betweenness.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "graph_builders.hpp"

namespace gsx::network {
namespace {

TEST(ApproximateBetweenness, ErrorWithinStatedBound) {
  const ContactGraph g = testing::fixture_graph("slab_N1999.contacts.csv", 1999);
  const Betweenness exact = exact_betweenness(g);
  for (const std::size_t k : {64u, 400u}) {
    const ApproximateBetweenness approx = approximate_betweenness(g, {.sources = k, .seed = 3});
    ASSERT_EQ(approx.sources, k);
    const double eps = sampling_error_bound(1999, k, 0.01);
    double worst = 0.0;
    double mean_exact = 0.0;
    double mean_approx = 0.0;
    for (NodeId v = 0; v < g.node_count(); ++v) {
      worst = std::max(worst, std::abs(approx.estimate.b[v] - exact.b[v]));
      mean_exact += exact.b[v];
      mean_approx += approx.estimate.b[v];
    }
    EXPECT_LE(worst, eps) << k << " sources";
    EXPECT_GT(worst, 0.0);
    // The mean over nodes is an average of many terms: far tighter than the worst case.
    EXPECT_NEAR(mean_approx / mean_exact, 1.0, 0.2) << k << " sources";
  }
}

TEST(ApproximateBetweenness, AllSourcesIsExact) {
  const ContactGraph g = testing::graph_of(40, testing::random_edges(40, 0.1, 9));
  const ApproximateBetweenness approx = approximate_betweenness(g, {.sources = 100});
  EXPECT_EQ(approx.sources, 40u);
  EXPECT_EQ(approx.estimate.b, exact_betweenness(g).b);
  EXPECT_EQ(sampling_error_bound(40, 40, 0.01), 0.0);
}

TEST(ApproximateBetweenness, BoundFormula) {
  // eps = N/(N-1) sqrt(ln(2N/delta) / (2k)).
  EXPECT_NEAR(sampling_error_bound(1000, 500, 0.05),
              1000.0 / 999.0 * std::sqrt(std::log(40000.0) / 1000.0), 1e-15);
}

}  // namespace
}  // namespace gsx::network

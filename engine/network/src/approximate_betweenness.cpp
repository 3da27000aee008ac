#include "gsx/network/approximate_betweenness.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "batched_brandes.hpp"
#include "totals_to_betweenness.hpp"
#include "traversal_graph.hpp"

namespace gsx::network {

double sampling_error_bound(std::size_t nodes, std::size_t sources, double delta) {
  if (nodes < 3 || sources >= nodes) return 0.0;
  if (sources == 0 || !(delta > 0.0 && delta < 1.0)) {
    throw std::invalid_argument("sampling_error_bound: need sources > 0 and 0 < delta < 1");
  }
  const auto n = static_cast<double>(nodes);
  return n / (n - 1.0) *
         std::sqrt(std::log(2.0 * n / delta) / (2.0 * static_cast<double>(sources)));
}

ApproximateBetweenness approximate_betweenness(const ContactGraph& graph,
                                               const SamplingOptions& options) {
  const std::size_t n = graph.node_count();
  const std::size_t k = std::min(options.sources, n);
  if (k == 0 && n > 0) throw std::invalid_argument("approximate_betweenness: zero sources");
  // Partial Fisher-Yates over the nodes; mt19937_64 and the rejection step are fully specified,
  // so a seed gives the same sample everywhere.
  std::vector<NodeId> nodes(n);
  std::iota(nodes.begin(), nodes.end(), NodeId{0});
  std::mt19937_64 rng(options.seed);
  for (std::size_t i = 0; i < k; ++i) {
    const std::uint64_t range = n - i;
    const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                                std::numeric_limits<std::uint64_t>::max() % range;
    std::uint64_t r = rng();
    while (r >= limit) r = rng();
    std::swap(nodes[i], nodes[i + r % range]);
  }
  const detail::TraversalGraph traversal(graph);
  std::vector<std::uint32_t> sources(k);
  for (std::size_t i = 0; i < k; ++i) sources[i] = traversal.internal_of[nodes[i]];
  std::sort(sources.begin(), sources.end());
  ApproximateBetweenness result;
  result.sources = k;
  const double factor = k == 0 ? 1.0 : static_cast<double>(n) / static_cast<double>(k);
  result.estimate = detail::totals_to_betweenness(
      detail::sum_sources(traversal, sources, 1, options.betweenness.threads), factor);
  return result;
}

}  // namespace gsx::network

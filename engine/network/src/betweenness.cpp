#include "gsx/network/betweenness.hpp"

#include <cmath>
#include <numeric>

#include "batched_brandes.hpp"
#include "totals_to_betweenness.hpp"
#include "traversal_graph.hpp"

namespace gsx::network {

double Betweenness::mean_path_length() const {
  return reachable_pairs == 0
             ? 0.0
             : static_cast<double>(path_length_sum) / static_cast<double>(reachable_pairs);
}

namespace detail {

Betweenness totals_to_betweenness(const FixedPointTotals& totals, double factor) {
  const std::size_t n = totals.dependency.size();
  Betweenness result;
  result.b.assign(n, 0.0);
  if (n >= 3) {
    const double pairs = static_cast<double>(n - 1) * static_cast<double>(n - 2);
    const double unit = std::ldexp(1.0, -totals.scale_bits);
    for (std::size_t v = 0; v < n; ++v) {
      result.b[v] = static_cast<double>(totals.dependency[v]) * unit * factor / pairs;
    }
  }
  const auto scaled = [factor](std::int64_t count) {
    return factor == 1.0
               ? static_cast<std::uint64_t>(count)
               : static_cast<std::uint64_t>(std::llround(static_cast<double>(count) * factor));
  };
  result.path_length_sum = scaled(totals.path_length_sum);
  result.reachable_pairs = scaled(totals.reachable_pairs);
  return result;
}

}  // namespace detail

Betweenness exact_betweenness(const ContactGraph& graph, const BetweennessOptions& options) {
  const detail::TraversalGraph traversal(graph);
  // Isolated nodes reach nothing: only the connected ones are sources.
  std::vector<std::uint32_t> sources(traversal.connected_nodes);
  std::iota(sources.begin(), sources.end(), 0u);
  return detail::totals_to_betweenness(detail::sum_sources(traversal, sources, 1, options.threads));
}

}  // namespace gsx::network

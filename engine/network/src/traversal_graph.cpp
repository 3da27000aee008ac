#include "traversal_graph.hpp"

#include <algorithm>

namespace gsx::network::detail {

TraversalGraph::TraversalGraph(const ContactGraph& graph) {
  const std::size_t n = graph.node_count();
  constexpr std::uint32_t kUnseen = ~std::uint32_t{0};
  internal_of.assign(n, kUnseen);
  original_of.reserve(n);
  for (std::size_t root = 0; root < n; ++root) {
    if (internal_of[root] != kUnseen || graph.degree(static_cast<NodeId>(root)) == 0) continue;
    std::size_t head = original_of.size();
    internal_of[root] = static_cast<std::uint32_t>(original_of.size());
    original_of.push_back(static_cast<NodeId>(root));
    while (head < original_of.size()) {
      for (NodeId w : graph.neighbours(original_of[head++])) {
        if (internal_of[w] != kUnseen) continue;
        internal_of[w] = static_cast<std::uint32_t>(original_of.size());
        original_of.push_back(w);
      }
    }
  }
  connected_nodes = original_of.size();
  for (std::size_t v = 0; v < n; ++v) {
    if (internal_of[v] != kUnseen) continue;
    internal_of[v] = static_cast<std::uint32_t>(original_of.size());
    original_of.push_back(static_cast<NodeId>(v));
  }
  offsets.assign(n + 1, 0);
  targets.reserve(graph.targets().size());
  for (std::size_t u = 0; u < n; ++u) {
    for (NodeId w : graph.neighbours(original_of[u])) targets.push_back(internal_of[w]);
    offsets[u + 1] = static_cast<std::uint32_t>(targets.size());
  }
}

}  // namespace gsx::network::detail

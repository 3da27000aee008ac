#pragma once
// The contact graph relabelled for traversal: nodes in breadth-first order (component by
// component, isolated nodes last), so that neighbours sit close in memory and consecutive
// internal ids make good batches of sources. Each adjacency list stays sorted by ORIGINAL id,
// so the floating-point sums of a traversal run in an order that depends on the graph only, not
// on the relabelling or on which other sources share the batch.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gsx/network/contact_graph.hpp"

namespace gsx::network::detail {

struct TraversalGraph {
  explicit TraversalGraph(const ContactGraph& graph);

  std::size_t node_count() const { return original_of.size(); }

  std::vector<std::uint32_t> offsets;
  std::vector<std::uint32_t> targets;      // internal ids
  std::vector<NodeId> original_of;         // internal -> original node id
  std::vector<std::uint32_t> internal_of;  // original -> internal
  std::size_t connected_nodes = 0;         // internal ids below this have degree > 0
};

}  // namespace gsx::network::detail

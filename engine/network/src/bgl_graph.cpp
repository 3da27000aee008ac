#include "gsx/network/bgl_graph.hpp"

#include <utility>
#include <vector>

namespace gsx::network {

BglGraph to_bgl(const ContactGraph& graph) {
  std::vector<std::pair<std::size_t, std::size_t>> arcs;
  arcs.reserve(graph.targets().size());
  for (NodeId v = 0; v < graph.node_count(); ++v) {
    for (NodeId w : graph.neighbours(v)) arcs.emplace_back(v, w);
  }
  // GCC 12 reports a false -Warray-bounds inside BGL's sorted-edges constructor when inlined
  // here; the multi-pass constructor is equivalent for sorted input.
  return BglGraph(boost::edges_are_unsorted_multi_pass, arcs.begin(), arcs.end(),
                  graph.node_count());
}

}  // namespace gsx::network

#include "gsx/network/coordination.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gsx::network {

double non_rattler_coordination(const ContactGraph& graph) {
  std::size_t isolated = 0;
  std::size_t single = 0;
  for (NodeId v = 0; v < graph.node_count(); ++v) {
    isolated += graph.degree(v) == 0 ? 1 : 0;
    single += graph.degree(v) == 1 ? 1 : 0;
  }
  const std::size_t counted = graph.node_count() - isolated - single;
  if (counted == 0) return 0.0;
  return static_cast<double>(2 * graph.edge_count() - single) / static_cast<double>(counted);
}

double load_bearing_coordination(const Snapshot& snapshot, const ContactGraph& graph,
                                 double fraction) {
  if (!snapshot.has_forces()) {
    throw std::invalid_argument("load_bearing_coordination: the snapshot has no contact forces");
  }
  if (graph.node_count() == 0) return 0.0;
  // Each gouge-gouge pair once, as in the graph (a pair listed twice keeps its first force).
  std::vector<std::pair<std::uint64_t, double>> pairs;
  pairs.reserve(snapshot.contacts.size());
  for (std::size_t k = 0; k < snapshot.contacts.size(); ++k) {
    const Contact& c = snapshot.contacts[k];
    if (c.i == c.j || !snapshot.is_node(c.i) || !snapshot.is_node(c.j)) continue;
    const std::uint64_t key = (std::uint64_t{std::min(c.i, c.j)} << 32) | std::max(c.i, c.j);
    pairs.emplace_back(key, snapshot.forces[k].fn);
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  pairs.erase(std::unique(pairs.begin(), pairs.end(),
                          [](const auto& a, const auto& b) { return a.first == b.first; }),
              pairs.end());
  if (pairs.empty()) return 0.0;
  double sum = 0;
  for (const auto& [key, fn] : pairs) sum += fn;
  const double threshold = fraction * sum / static_cast<double>(pairs.size());
  const auto bearing = std::count_if(pairs.begin(), pairs.end(),
                                     [&](const auto& pair) { return pair.second > threshold; });
  return 2.0 * static_cast<double>(bearing) / static_cast<double>(graph.node_count());
}

double mean_degree(const ContactGraph& graph, std::span<const std::uint8_t> counted) {
  if (counted.size() != graph.node_count()) {
    throw std::invalid_argument("mean_degree: " + std::to_string(counted.size()) + " flags for " +
                                std::to_string(graph.node_count()) + " nodes");
  }
  std::size_t nodes = 0;
  std::size_t ends = 0;
  for (NodeId v = 0; v < graph.node_count(); ++v) {
    if (counted[v] == 0) continue;
    ++nodes;
    ends += graph.degree(v);
  }
  return nodes == 0 ? 0.0 : static_cast<double>(ends) / static_cast<double>(nodes);
}

}  // namespace gsx::network

#include "gsx/network/contact_graph.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace gsx::network {
namespace {

// CSR from an undirected edge list: both directions, sorted, duplicates and self-loops dropped.
void build_csr(std::size_t node_count, std::span<const std::pair<NodeId, NodeId>> edges,
               std::vector<std::uint32_t>& offsets, std::vector<NodeId>& targets) {
  std::vector<std::uint32_t> degree(node_count + 1, 0);
  for (const auto& [u, v] : edges) {
    if (u == v) continue;
    ++degree[u];
    ++degree[v];
  }
  offsets.assign(node_count + 1, 0);
  for (std::size_t v = 0; v < node_count; ++v) offsets[v + 1] = offsets[v] + degree[v];
  targets.assign(offsets[node_count], 0);
  std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
  for (const auto& [u, v] : edges) {
    if (u == v) continue;
    targets[fill[u]++] = v;
    targets[fill[v]++] = u;
  }
  // Sort each list, drop repeats, and compact.
  std::uint32_t write = 0;
  for (std::size_t v = 0; v < node_count; ++v) {
    auto first = targets.begin() + offsets[v];
    auto last = targets.begin() + offsets[v + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    offsets[v] = write;
    for (auto it = first; it != last; ++it) targets[write++] = *it;
  }
  offsets[node_count] = write;
  targets.resize(write);
}

}  // namespace

ContactGraph ContactGraph::from_snapshot(const Snapshot& snapshot) {
  const std::size_t n = snapshot.particle_count;
  if (!snapshot.is_plate.empty() && snapshot.is_plate.size() != n) {
    throw std::invalid_argument("snapshot: is_plate has " +
                                std::to_string(snapshot.is_plate.size()) + " flags for " +
                                std::to_string(n) + " particles");
  }
  if (snapshot.has_forces() && snapshot.forces.size() != snapshot.contacts.size()) {
    throw std::invalid_argument("snapshot: " + std::to_string(snapshot.forces.size()) +
                                " forces for " + std::to_string(snapshot.contacts.size()) +
                                " contacts");
  }
  constexpr NodeId kNotNode = ~NodeId{0};
  std::vector<NodeId> node_of_particle(n, kNotNode);
  ContactGraph graph;
  for (std::size_t p = 0; p < n; ++p) {
    if (snapshot.is_node(static_cast<ParticleId>(p))) {
      node_of_particle[p] = static_cast<NodeId>(graph.particle_of_node_.size());
      graph.particle_of_node_.push_back(static_cast<ParticleId>(p));
    }
  }
  std::vector<std::pair<NodeId, NodeId>> edges;
  edges.reserve(snapshot.contacts.size());
  for (std::size_t k = 0; k < snapshot.contacts.size(); ++k) {
    const Contact& c = snapshot.contacts[k];
    if (c.i >= n || c.j >= n) {
      throw std::invalid_argument("snapshot: contact " + std::to_string(k) + " (" +
                                  std::to_string(c.i) + "," + std::to_string(c.j) +
                                  ") names a particle outside [0, " + std::to_string(n) + ")");
    }
    if (c.i == c.j) {
      throw std::invalid_argument("snapshot: contact " + std::to_string(k) + " joins particle " +
                                  std::to_string(c.i) + " to itself");
    }
    const NodeId u = node_of_particle[c.i];
    const NodeId v = node_of_particle[c.j];
    if (u != kNotNode && v != kNotNode) edges.emplace_back(u, v);
  }
  build_csr(graph.particle_of_node_.size(), edges, graph.offsets_, graph.targets_);
  return graph;
}

ContactGraph ContactGraph::from_edges(std::size_t node_count,
                                      std::span<const std::pair<NodeId, NodeId>> edges) {
  for (const auto& [u, v] : edges) {
    if (u >= node_count || v >= node_count) {
      throw std::invalid_argument("edge (" + std::to_string(u) + "," + std::to_string(v) +
                                  ") names a node outside [0, " + std::to_string(node_count) + ")");
    }
  }
  ContactGraph graph;
  graph.particle_of_node_.resize(node_count);
  for (std::size_t v = 0; v < node_count; ++v)
    graph.particle_of_node_[v] = static_cast<ParticleId>(v);
  build_csr(node_count, edges, graph.offsets_, graph.targets_);
  return graph;
}

}  // namespace gsx::network

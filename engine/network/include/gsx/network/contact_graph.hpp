#pragma once
// The contact graph of the gouge particles of a snapshot, in compressed sparse row form.
// Nodes are the gouge particles numbered 0..node_count()-1 in increasing particle id (plate
// grains are dropped); each adjacency list is sorted and free of duplicates and self-loops.
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "gsx/network/snapshot.hpp"

namespace gsx::network {

using NodeId = std::uint32_t;

class ContactGraph {
 public:
  ContactGraph() = default;
  // Throws std::invalid_argument for a contact naming a particle outside [0, particle_count),
  // a particle in contact with itself, or an is_plate / forces vector of the wrong size.
  static ContactGraph from_snapshot(const Snapshot& snapshot);
  // Undirected edges (u, v) between nodes 0..node_count-1, for tests and other sources.
  static ContactGraph from_edges(std::size_t node_count,
                                 std::span<const std::pair<NodeId, NodeId>> edges);

  std::size_t node_count() const { return offsets_.size() - 1; }
  std::size_t edge_count() const { return targets_.size() / 2; }
  std::span<const NodeId> neighbours(NodeId v) const {
    return {targets_.data() + offsets_[v], targets_.data() + offsets_[v + 1]};
  }
  std::uint32_t degree(NodeId v) const { return offsets_[v + 1] - offsets_[v]; }
  // Particle id of each node (identity when the snapshot has no plate grains).
  std::span<const ParticleId> particle_of_node() const { return particle_of_node_; }
  std::span<const std::uint32_t> offsets() const { return offsets_; }
  std::span<const NodeId> targets() const { return targets_; }

  friend bool operator==(const ContactGraph&, const ContactGraph&) = default;

 private:
  std::vector<std::uint32_t> offsets_{0};
  std::vector<NodeId> targets_;
  std::vector<ParticleId> particle_of_node_;
};

}  // namespace gsx::network

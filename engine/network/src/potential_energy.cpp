#include <stdexcept>
#include <string>

#include "gsx/network/measures.hpp"

namespace gsx::network {

std::vector<double> potential_energy(const Snapshot& snapshot, const ContactGraph& graph) {
  if (!snapshot.has_forces()) return {};
  constexpr NodeId kNotNode = ~NodeId{0};
  std::vector<NodeId> node_of_particle(snapshot.particle_count, kNotNode);
  const auto particles = graph.particle_of_node();
  for (NodeId v = 0; v < particles.size(); ++v) node_of_particle[particles[v]] = v;
  std::vector<double> pe(graph.node_count(), 0.0);
  for (std::size_t k = 0; k < snapshot.contacts.size(); ++k) {
    const ContactForce& f = snapshot.forces[k];
    if (!(f.kn > 0.0) || (f.ft != 0.0 && !(f.kt > 0.0))) {
      throw std::invalid_argument("snapshot: contact " + std::to_string(k) +
                                  " has a non-positive stiffness (kn " + std::to_string(f.kn) +
                                  ", kt " + std::to_string(f.kt) + ")");
    }
    // Paper, Results: PE = F_n^2/k_n + F_t^2/k_t per contact, half to each particle.
    const double tangential = f.ft == 0.0 ? 0.0 : f.ft * f.ft / f.kt;
    const double share = 0.5 * (f.fn * f.fn / f.kn + tangential);
    for (const ParticleId p : {snapshot.contacts[k].i, snapshot.contacts[k].j}) {
      if (node_of_particle[p] != kNotNode) pe[node_of_particle[p]] += share;
    }
  }
  return pe;
}

}  // namespace gsx::network

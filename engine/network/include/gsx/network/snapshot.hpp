#pragma once
// The plain snapshot the network analysis reads: particles, their contacts and, optionally, the
// contact forces and stiffnesses. It knows nothing of engine/dem, so contact data from any DEM
// code (LIGGGHTS dumps, gsx's own snapshots) can be analysed.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gsx::network {

using ParticleId = std::uint32_t;

// One contact between particles i and j (0-based particle ids, i != j, in either order).
struct Contact {
  ParticleId i = 0;
  ParticleId j = 0;
};

// Normal and tangential force magnitudes and spring stiffnesses of one contact, SI units.
struct ContactForce {
  double fn = 0.0;
  double ft = 0.0;
  double kn = 0.0;
  double kt = 0.0;
};

struct Snapshot {
  // Particles are ids [0, particle_count).
  std::size_t particle_count = 0;
  // Empty: every particle is a gouge particle (a node). Otherwise one flag per particle; a
  // non-zero flag marks a plate grain, which is not a node of the contact graph.
  std::vector<std::uint8_t> is_plate{};
  // Each contact once; a pair listed twice counts once in the graph.
  std::vector<Contact> contacts{};
  // Empty, or one entry per contact (same order) when forces are known; used for PE only.
  std::vector<ContactForce> forces{};

  bool has_forces() const { return !forces.empty(); }
  bool is_node(ParticleId p) const { return is_plate.empty() || is_plate[p] == 0; }
};

}  // namespace gsx::network

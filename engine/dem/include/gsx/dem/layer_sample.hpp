#pragma once
// What a sheared layer reports: a time-series row (LayerSample) and a full snapshot of particles
// and contacts (LayerSnapshot).
#include <cstdint>
#include <vector>

#include "gsx/dem/contact_history.hpp"
#include "gsx/dem/types.hpp"

namespace gsx::dem {

enum class LayerPhase : std::uint8_t {
  kPacked = 0,        // built, not yet run
  kCompressing = 1,   // consolidation, top plate descending at the compression speed
  kSettling = 2,      // consolidation, top plate free under the load
  kConsolidated = 3,  // consolidation finished (criterion met or time exhausted)
  kShearing = 4,
};

const char* to_string(LayerPhase phase);

// One row of the time series. Forces are those the gouge exerts on the top plate (its contacts
// with free grains): the shear force resists the motion, so shear_force = -F_x and
// normal_force = F_y. mu is the paper's friction, shear stress over the confining stress
// (tau / sigma, sigma the applied load over lx lz); force_ratio = F_x / F_y measured beside it
// (the two differ while the plate accelerates, during slips).
struct LayerSample {
  std::uint64_t step = 0;
  double time = 0;  // s, since the start of the run (packing)
  LayerPhase phase = LayerPhase::kPacked;
  double shear_displacement = 0;  // m, top plate x since the start of the shear
  double drive_displacement = 0;  // m, the driver's x since the start of the shear
  double shear_force = 0;         // N
  double normal_force = 0;        // N
  double mu = 0;                  // tau / sigma = shear_force / applied load
  double force_ratio = 0;         // shear_force / normal_force (0 when normal_force <= 0)
  double normal_stress = 0;       // sigma_n = normal_force / (length_x depth_z), Pa
  double shear_stress = 0;        // tau = shear_force / (length_x depth_z), Pa
  double thickness = 0;           // h, between the plates' grain-centre planes, m
  // 1 - V_gouge / (length_x h_c depth_z), h_c between the plates' contact surfaces: the planes
  // one mean plate-grain radius inside the grain-centre planes, so no plate grain counts as pore.
  double porosity = 0;
  double coordination = 0;      // z-bar: 2 x gouge-gouge contacts / gouge grains
  double kinetic_energy = 0;    // J, gouge grains (translation + rotation)
  double inertial_number = 0;   // I = (v_drive / h) d_mean / sqrt(sigma_load / rho)
  double plate_velocity_x = 0;  // m/s, top plate
  double plate_velocity_y = 0;  // m/s, top plate
};

// A snapshot: particle ids are indices; gouge grains come first (0 .. grain_count - 1), then the
// bottom plate's grains, then the top plate's. Contacts have positive overlap; j < 0 is a z wall
// (j = -1 - wall index).
struct LayerSnapshot {
  std::uint64_t step = 0;
  double time = 0;
  double shear_displacement = 0;
  std::size_t grain_count = 0;
  std::vector<Vec3> position;
  std::vector<double> radius;
  std::vector<Vec3> velocity;
  std::vector<Vec3> angular_velocity;
  std::vector<std::int32_t> body;  // -1: gouge grain; 0: bottom plate; 1: top plate
  std::vector<ContactRecord> contacts;
};

}  // namespace gsx::dem

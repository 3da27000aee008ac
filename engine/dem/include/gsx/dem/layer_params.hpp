#pragma once
// Typed parameters of a sheared granular layer (the paper's Method and Fig. 1a), one struct per
// stage: LayerSpec builds the packing and plates (pack), LayerLoad and ConsolidationParams
// compress it (consolidate), ShearParams drive it (shear). SI units; defaults are the paper's.
//
// Geometry: x is the shear direction and periodic over [0, length_x); y is normal to the plates;
// z is the depth, bounded by frictionless flat walls at z = 0 and z = depth_z. The bottom plate's
// grain centres lie in the plane y = 0, the top plate's above the gouge.
#include <cstddef>
#include <cstdint>
#include <optional>

#include "gsx/dem/material.hpp"

namespace gsx::dem {

struct LayerSpec {
  std::size_t grain_count = 7996;  // gouge grains
  double d_min = 90e-6;            // gouge and plate grain diameters, uniform in [d_min, d_max]
  double d_max = 150e-6;
  double length_x = 11e-3;
  // Nominal thickness, for reference only: the loose packing is placed in a box of height
  // max(thickness_y, V_solid / (loose_solid_fraction * length_x * depth_z)) and consolidation
  // sets the actual h. Choose grain_count ~ 0.58 * length_x * thickness_y * depth_z / V_grain to
  // end near thickness_y (7996 grains: 11 x 1.5 x 0.8 mm^3).
  double thickness_y = 1.5e-3;
  double depth_z = 0.8e-3;
  double loose_solid_fraction = 0.25;
  std::uint64_t seed = 1;

  Material grain{65e9, 0.25, 2900};  // gouge, plate grains and z walls alike
  double restitution = 0.87;
  double friction = 0.5;  // grain-grain and grain-plate; the z walls are frictionless

  double plate_spacing = 0;  // plate grid spacing; 0: the mean diameter (see plate_grains.hpp)
  double plate_mass = 0;     // top plate mass [kg]; 0: the summed mass of its grains

  double timestep = 15e-9;
  double skin = 20e-6;
};

enum class LoadingProtocol : std::uint8_t {
  kConstantPressure = 0,  // load = normal_stress * length_x * depth_z
  kConstantForce = 1,     // load = normal_force
};

struct LayerLoad {
  LoadingProtocol protocol = LoadingProtocol::kConstantPressure;
  double normal_stress = 500e3;  // Pa, for constant_pressure
  double normal_force = 0;       // N, for constant_force
};

// The normal load on a top plate of length_x * depth_z [N]: the one place stress and area meet.
inline double applied_load(const LayerLoad& load, double length_x, double depth_z) {
  return load.protocol == LoadingProtocol::kConstantPressure
             ? load.normal_stress * (length_x * depth_z)
             : load.normal_force;
}
// The stress that load applies [Pa] (sigma of mu = tau / sigma, and of the inertial number).
inline double applied_stress(const LayerLoad& load, double length_x, double depth_z) {
  return applied_load(load, length_x, depth_z) / (length_x * depth_z);
}

// Consolidation: the top plate first descends at compression_speed (x held, y prescribed) until
// the gouge pushes it with the full load; then it is free in y under the load until the
// equilibrium criterion holds at `consecutive_checks` checks in a row, `check_interval` apart:
//   kinetic energy of the gouge grains in contact <= kinetic_energy_tolerance * N * sigma *
//   d_mean^3 (sigma = load / (length_x depth_z); 1e-6 is an rms grain speed of ~2.6 cm/s at
//   500 kPa; rattlers, which without gravity may drift or spin long after the skeleton is
//   still, are left out), and
//   |top plate velocity| <= plate_speed_tolerance, and
//   |normal force from the gouge - load| <= force_tolerance * load.
struct ConsolidationParams {
  double compression_speed = 1.0;  // m/s
  double kinetic_energy_tolerance = 1e-6;
  double plate_speed_tolerance = 1e-4;  // m/s
  double force_tolerance = 0.01;
  double check_interval = 1.5e-6;  // s (100 steps of 15 ns)
  int consecutive_checks = 3;
  double max_duration = 0.05;  // s; consolidate() stops there and reports reached = false
  double sample_interval = 0;  // s between time-series rows during consolidation; 0: none
  // Grain-grain and grain-plate friction while consolidating; unset: LayerSpec::friction. A lower
  // value lets the grains slide into a denser pack (a common DEM practice: mu = 0 gives about
  // the random close packing); LayerSpec::friction is restored when consolidation ends, before
  // the shear, with no tangential history in the contacts if it was 0.
  std::optional<double> friction;
};

// Shear: the top plate moves in x at `velocity` (displacement control), or, with a drive
// spring, a driver does and pulls the plate (free in x, its mass) through a spring of
// `drive_stiffness` N/m (spring-slider loading). y stays free under the consolidation load.
struct ShearParams {
  double velocity = 0.6e-3;         // m/s
  double drive_stiffness = 0;       // N/m; 0: no spring, the plate itself moves at `velocity`
  double sample_interval = 1.5e-6;  // s between time-series rows (0: none)
  double snapshot_interval = 0;     // s between snapshots (0: none)
};

}  // namespace gsx::dem

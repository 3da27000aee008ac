#pragma once
// The state of a ShearedLayer (private to the engine): the World and everything the layer adds
// to it. Particle order: gouge grains [0, grain_count), then the bottom plate's grains, then the
// top plate's; body 0 is the bottom plate, body 1 the top plate.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "gsx/dem/layer.hpp"
#include "gsx/dem/world.hpp"
#include "top_plate_control.hpp"

namespace gsx::dem::detail {

inline constexpr int kBottomPlate = 0;
inline constexpr int kTopPlate = 1;
inline constexpr int kGrainMaterial = 0;  // gouge, plate grains and z walls: the only material

// The layer's parameter checks: throws std::invalid_argument("<field>: <reason>") unless ok.
inline void require(bool ok, const std::string& field, const std::string& reason) {
  if (!ok) throw std::invalid_argument(field + ": " + reason);
}

// Translational + rotational kinetic energy of particle i.
inline double grain_kinetic_energy(const Particles& p, std::size_t i) {
  return 0.5 * (p.mass[i] * p.velocity[i].squaredNorm() +
                p.inertia[i] * p.angular_velocity[i].squaredNorm());
}

struct LayerState {
  LayerSpec spec;
  LayerLoad load;
  ConsolidationParams consolidation;
  ShearParams shear;
  LayerPhase phase = LayerPhase::kPacked;
  std::unique_ptr<World> world;

  // Saved in the checkpoint:
  std::uint64_t consolidation_start_step = 0;
  int consecutive_checks_met = 0;
  std::uint64_t shear_start_step = 0;
  double plate_x_at_shear_start = 0;  // top plate reference x (unwrapped) when the shear began
  bool quasi_static = true;
  double max_inertial_number = 0;

  // Derived from the particles (recomputed on load):
  double gouge_volume = 0;
  double mean_diameter = 0;
  double bottom_plate_mean_radius = 0;  // of its grains: their contact surface lies this far
  double top_plate_mean_radius = 0;     // inside the plane of their centres

  double area() const { return spec.length_x * spec.depth_z; }
  double load_force() const { return applied_load(load, spec.length_x, spec.depth_z); }  // N
  double applied_stress() const { return dem::applied_stress(load, spec.length_x, spec.depth_z); }
  // The driver's x displacement after `step` (the drive moves from the shear start on).
  double drive_displacement(std::uint64_t step) const {
    if (phase != LayerPhase::kShearing) return 0;
    return shear.velocity * static_cast<double>(step - shear_start_step) * world->params().timestep;
  }
};

// Recomputes gouge_volume, mean_diameter and the plates' mean grain radii from the particles.
void compute_derived(LayerState& state);

LayerSample measure_sample(const LayerState& state);
LayerSnapshot take_snapshot(const LayerState& state);

}  // namespace gsx::dem::detail

// What a sheared layer measures: time-series rows and snapshots (layer_sample.hpp).
#include <cmath>

#include "gsx/dem/quasi_static.hpp"
#include "layer_state.hpp"

namespace gsx::dem {

const char* to_string(LayerPhase phase) {
  switch (phase) {
    case LayerPhase::kPacked:
      return "packed";
    case LayerPhase::kCompressing:
      return "compressing";
    case LayerPhase::kSettling:
      return "settling";
    case LayerPhase::kConsolidated:
      return "consolidated";
    case LayerPhase::kShearing:
      return "shearing";
  }
  return "unknown";
}

namespace detail {

LayerSample measure_sample(const LayerState& s) {
  const World& world = *s.world;
  const Particles& p = world.particles();
  const RigidBody& bottom = world.bodies()[kBottomPlate];
  const RigidBody& top = world.bodies()[kTopPlate];
  const std::size_t n = s.spec.grain_count;
  LayerSample row;
  row.step = world.step_count();
  row.time = world.time();
  row.phase = s.phase;
  if (s.phase == LayerPhase::kShearing) {
    row.shear_displacement = top.position.x() - s.plate_x_at_shear_start;
    row.drive_displacement = s.drive_displacement(row.step);
  }
  // The gouge pushes the plate up (+y) and drags it back (-x) against the shear.
  row.shear_force = -top.contact_force_from_free.x();
  row.normal_force = top.contact_force_from_free.y();
  row.mu = row.shear_force / s.load_force();  // tau / sigma (paper, Method)
  row.force_ratio = row.normal_force > 0 ? row.shear_force / row.normal_force : 0;
  row.normal_stress = row.normal_force / s.area();
  row.shear_stress = row.shear_force / s.area();
  row.thickness = top.position.y() - bottom.position.y();
  const double contact_gap = row.thickness - s.bottom_plate_mean_radius - s.top_plate_mean_radius;
  row.porosity = 1 - s.gouge_volume / (s.area() * contact_gap);
  std::size_t gouge_contacts = 0;
  for (const ContactRecord& c : world.contacts()) {
    if (c.overlap > 0 && c.j >= 0 && static_cast<std::size_t>(c.i) < n &&
        static_cast<std::size_t>(c.j) < n) {
      ++gouge_contacts;
    }
  }
  row.coordination = 2.0 * static_cast<double>(gouge_contacts) / static_cast<double>(n);
  double energy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    energy += grain_kinetic_energy(p, i);
  }
  row.kinetic_energy = energy;
  const double drive_speed = s.phase == LayerPhase::kShearing ? s.shear.velocity : 0;
  row.inertial_number = inertial_number(drive_speed / row.thickness, s.mean_diameter,
                                        s.applied_stress(), s.spec.grain.density);
  row.plate_velocity_x = top.velocity.x();
  row.plate_velocity_y = top.velocity.y();
  return row;
}

LayerSnapshot take_snapshot(const LayerState& s) {
  const World& world = *s.world;
  const Particles& p = world.particles();
  LayerSnapshot snap;
  snap.step = world.step_count();
  snap.time = world.time();
  if (s.phase == LayerPhase::kShearing) {
    snap.shear_displacement = world.bodies()[kTopPlate].position.x() - s.plate_x_at_shear_start;
  }
  snap.grain_count = s.spec.grain_count;
  snap.position = p.position;
  snap.radius = p.radius;
  snap.velocity = p.velocity;
  snap.angular_velocity = p.angular_velocity;
  snap.body = p.body;
  snap.contacts = world.contacts();
  return snap;
}

}  // namespace detail
}  // namespace gsx::dem

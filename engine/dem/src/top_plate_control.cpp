// The top plate's controller (top_plate_control.hpp).
#include "top_plate_control.hpp"

#include "layer_state.hpp"

namespace gsx::dem::detail {

void install_top_plate_control(const LayerState& state, World& world) {
  const LayerState* s = &state;
  world.set_body_controller(kTopPlate, [s](const World& w, RigidBody& plate) {
    if (plate.motion[1] == AxisMotion::kFree) plate.external_force.y() = -s->load_force();
    // Spring-slider loading: F_x = k (x_driver - x_plate), evaluated at the positions of the step
    // being completed (the World calls controllers before the clock advances, hence step + 1).
    if (s->phase == LayerPhase::kShearing && s->shear.drive_stiffness > 0) {
      const double driver = s->plate_x_at_shear_start + s->drive_displacement(w.step_count() + 1);
      plate.external_force.x() = s->shear.drive_stiffness * (driver - plate.position.x());
    }
  });
}

void begin_descent(RigidBody& plate, double speed) {
  plate.motion[1] = AxisMotion::kPrescribed;
  plate.velocity = Vec3(0, -speed, 0);
}

bool gouge_carries_load(const LayerState& state, const RigidBody& plate) {
  return plate.motion[1] == AxisMotion::kPrescribed &&
         plate.contact_force_from_free.y() >= state.load_force();
}

void release_under_load(const LayerState& state, RigidBody& plate) {
  plate.motion[1] = AxisMotion::kFree;
  plate.velocity.y() = 0;
  // The first half-kick of the next step uses it; the controller keeps it from then on.
  plate.external_force.y() = -state.load_force();
}

void begin_drive(RigidBody& plate, const ShearParams& shear) {
  if (shear.drive_stiffness > 0) {
    plate.motion[0] = AxisMotion::kFree;  // pulled by the spring (install_top_plate_control)
    plate.velocity.x() = 0;
    plate.external_force.x() = 0;
  } else {
    plate.motion[0] = AxisMotion::kPrescribed;
    plate.velocity.x() = shear.velocity;
  }
}

}  // namespace gsx::dem::detail

#include "scene/scene_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace gsx::scene {

void check_start_overlaps(const dem::World& world, Diagnostics& diagnostics) {
  const dem::Particles& p = world.particles();
  for (const dem::ContactRecord& c : world.contacts()) {
    const bool with_wall = c.j < 0;
    const double radius = with_wall
                              ? p.radius[c.i]
                              : std::min(p.radius[c.i], p.radius[static_cast<std::size_t>(c.j)]);
    const double fraction = c.overlap / radius;
    if (fraction <= kMaxStartOverlapFraction) continue;
    const std::string partner = with_wall ? fmt::format("wall /walls/{}", dem::wall_of_partner(c.j))
                                          : fmt::format("particle /particles/{}", c.j);
    diagnostics.add(fmt::format("/particles/{}", c.i),
                    fmt::format("overlaps {} by {:.3g} m, {:.2g} of the smaller radius (at most "
                                "{:g} at the start: Hertz's law is for small overlaps, and a deep "
                                "one throws the grains apart)",
                                partner, c.overlap, fraction, kMaxStartOverlapFraction));
  }
}

void check_state_sound(const dem::World& world) {
  const bool at_start = world.step_count() == 0;
  const dem::Particles& p = world.particles();
  const dem::MaterialTable& materials = world.materials();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool finite =
        p.position[i].allFinite() && p.velocity[i].allFinite() && p.angular_velocity[i].allFinite();
    if (!finite) {
      throw SceneRunDiverged(fmt::format(
          "particle {} has a position or velocity that is not a finite number at step {} (t = "
          "{:g} s): {}",
          i, world.step_count(), world.time(),
          at_start
              ? "as the scene gives it"
              : "likely two particles at one position, or overlaps too deep for the timestep"));
    }
    const dem::Material& material = materials.material(p.material[i]);
    const double wave_speed = std::sqrt(material.youngs_modulus / material.density);
    const double speed = p.velocity[i].norm();
    if (speed > kMaxSpeedFraction * wave_speed) {
      throw SceneRunDiverged(fmt::format(
          "particle {} moves at {:.3g} m/s at step {} (t = {:g} s), more than {:g} of its "
          "material's wave speed sqrt(E/rho) = {:.3g} m/s: {}",
          i, speed, world.step_count(), world.time(), kMaxSpeedFraction, wave_speed,
          at_start ? "the scene starts it faster than the contact law and timestep are meant for"
                   : "the integration has broken down; likely overlaps too deep at the start or a "
                     "timestep too long"));
    }
  }
}

}  // namespace gsx::scene

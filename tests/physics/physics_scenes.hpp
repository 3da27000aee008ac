#pragma once
// Small scenes shared by the physics tests.
#include <cmath>
#include <numbers>
#include <random>

#include "gsx/dem/world.hpp"

namespace gsx::dem::physics {

inline const Material kGlass{65e9, 0.25, 2900};

inline MaterialTable glass_table(double restitution, double friction) {
  MaterialTable t;
  const int glass = t.add_material("glass", kGlass);
  t.set_pair(glass, glass, {restitution, friction});
  return t;
}

inline double sphere_mass(double radius) {
  return kGlass.density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

// Hertz theory of an elastic head-on impact at relative speed v.
struct HertzImpact {
  double max_overlap, max_force, duration;
};
inline HertzImpact hertz_impact(double y_eff, double r_eff, double m_eff, double v) {
  HertzImpact h;
  h.max_overlap = std::pow(15.0 * m_eff * v * v / (16.0 * y_eff * std::sqrt(r_eff)), 0.4);
  h.max_force = 4.0 / 3.0 * y_eff * std::sqrt(r_eff) * std::pow(h.max_overlap, 1.5);
  // t_c = 2 (delta_max / v) int_0^1 (1 - x^(5/2))^(-1/2) dx = 2 (delta_max / v) G(7/5) G(1/2) /
  // G(9/10)
  const double integral = std::tgamma(1.4) * std::tgamma(0.5) / std::tgamma(0.9);
  h.duration = 2.0 * h.max_overlap / v * integral;
  return h;
}

// n_side^2 * layers glass grains (r in [50.0, 50.2] um, slightly overlapping) on a lattice between
// a frictional floor and frictionless z walls, periodic in x, with gravity, random velocities and
// spins, and a top plate (rigid body: prescribed x velocity, free in y under a load).
inline World dense_world(int threads, double skin, int n_side = 10, int layers = 6) {
  WorldParams p;
  const double a = 100e-6;
  p.box = {{0, 0, 0}, {n_side * a, (layers + 2) * a, n_side * a}, {true, false, false}};
  p.timestep = 8e-9;
  p.skin = skin;
  p.threads = threads;
  p.gravity = {0, -9.81, 0};
  World w(glass_table(0.87, 0.5), p);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::int32_t> plate;
  for (int l = 0; l < layers; ++l) {
    for (int iz = 0; iz < n_side; ++iz) {
      for (int ix = 0; ix < n_side; ++ix) {
        ParticleSpec s;
        s.position = {(ix + 0.5) * a + 0.05e-6 * u(rng), (l + 0.5) * a + 0.05e-6 * u(rng),
                      (iz + 0.5) * a + 0.05e-6 * u(rng)};
        s.radius = 50.1e-6 + 0.1e-6 * u(rng);
        s.velocity = {0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng)};
        s.angular_velocity = {2e3 * u(rng), 2e3 * u(rng), 2e3 * u(rng)};
        const int id = w.add_particle(s);
        if (l == layers - 1) plate.push_back(id);
      }
    }
  }
  w.add_wall({.point = {0, 0, 0}, .normal = {0, 1, 0}, .material = 0, .frictional = true});
  w.add_wall({.point = {0, 0, 0}, .normal = {0, 0, 1}, .material = 0, .frictional = false});
  w.add_wall(
      {.point = {0, 0, n_side * a}, .normal = {0, 0, -1}, .material = 0, .frictional = false});
  RigidBodySpec body;
  body.members = plate;
  body.motion = {AxisMotion::kPrescribed, AxisMotion::kFree, AxisMotion::kFixed};
  body.velocity = {0.05, 0, 0};
  body.mass = 1e-6;
  body.external_force = {0, -2e-3, 0};
  const int k = w.add_body(body);
  // A controller that depends on the measured force (as a servo would).
  w.set_body_controller(k, [](const World&, RigidBody& b) {
    b.external_force.y() = -2e-3 - 0.1 * b.contact_force_from_free.x();
  });
  return w;
}

}  // namespace gsx::dem::physics

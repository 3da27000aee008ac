// World: guardrails, rigid-body motion modes, body force sums, contact-history export/restore.
#include "gsx/dem/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gsx::dem {
namespace {

MaterialTable glass_table(double e = 0.87, double mu = 0.5) {
  MaterialTable t;
  const int glass = t.add_material("glass", {65e9, 0.25, 2900});
  t.set_pair(glass, glass, {e, mu});
  return t;
}

WorldParams params(double dt) {
  WorldParams p;
  p.box = {{-1e-3, -1e-3, -1e-3}, {1e-3, 1e-3, 1e-3}, {false, false, false}};
  p.timestep = dt;
  p.skin = 5e-6;
  p.threads = 1;
  return p;
}

TEST(Timestep, RayleighTimeOfPaperGlass) {
  const Material glass{65e9, 0.25, 2900};
  const double g = 65e9 / 2.5;
  const double expected = std::numbers::pi * 45e-6 * std::sqrt(2900 / g) / (0.1631 * 0.25 + 0.8766);
  EXPECT_DOUBLE_EQ(rayleigh_time(45e-6, glass), expected);
  // The paper's 15 ns is accepted for its smallest grains (d = 90 um).
  EXPECT_LT(15e-9, kDefaultRayleighFraction * expected);
}

TEST(Timestep, UnsafeTimestepIsRefusedWithLimitAndFix) {
  World w(glass_table(), params(40e-9));
  w.add_particle({.radius = 45e-6, .material = 0});
  try {
    w.initialize();
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("timestep 4e-08 s"), std::string::npos) << m;
    EXPECT_NE(m.find("Rayleigh"), std::string::npos) << m;
    EXPECT_NE(m.find("reduce the timestep to at most"), std::string::npos) << m;
  }
}

TEST(WorldSetup, MissingWallPairIsAnError) {
  MaterialTable t = glass_table();
  t.add_material("steel", {200e9, 0.3, 7800});
  World w(t, params(1e-9));
  w.add_particle({.radius = 45e-6, .material = 0});
  w.add_wall({.point = {0, -1e-4, 0}, .normal = {0, 1, 0}, .material = 1});
  EXPECT_THROW(w.initialize(), ConfigError);
}

TEST(RigidBody, PrescribedAndFreeAxes) {
  World w(glass_table(), params(1e-8));
  const int a = w.add_particle({.position = {0, 0, 0}, .radius = 50e-6, .material = 0});
  const int b = w.add_particle({.position = {1e-4, 0, 0}, .radius = 50e-6, .material = 0});
  RigidBodySpec spec;
  spec.members = {b, a};
  spec.motion = {AxisMotion::kPrescribed, AxisMotion::kFree, AxisMotion::kFixed};
  spec.velocity = {0.01, 0, 5.0};  // the z velocity is ignored: fixed axis
  spec.mass = 2e-6;
  spec.external_force = {0, -4e-6, 0};
  const int k = w.add_body(spec);
  w.initialize();
  const int steps = 100;
  w.run(steps);
  const double t = steps * 1e-8;
  const RigidBody& body = w.bodies()[k];
  // The two members overlap but do not interact (same body): only the external force acts.
  EXPECT_EQ(body.contact_force, Vec3::Zero());
  EXPECT_NEAR(body.position.x(), 0.5e-4 + 0.01 * t, 1e-15);
  EXPECT_NEAR(body.velocity.y(), -2.0 * t, 1e-12);
  EXPECT_NEAR(body.position.y(), -0.5 * 2.0 * t * t, 1e-16);
  EXPECT_EQ(body.position.z(), 0.0);
  EXPECT_NEAR(w.particles().position[b].x() - w.particles().position[a].x(), 1e-4, 1e-16);
  EXPECT_EQ(w.particles().velocity[a], body.velocity);
}

TEST(RigidBody, ContactForceSumsAndTheShareFromFreeGrains) {
  World w(glass_table(1.0, 0.0), params(1e-9));
  const int m0 = w.add_particle({.position = {0, 0, 0}, .radius = 50e-6, .material = 0});
  const int m1 = w.add_particle({.position = {2e-4, 0, 0}, .radius = 50e-6, .material = 0});
  // A free grain pressed onto member 0, and a wall touching member 1.
  w.add_particle({.position = {0, 99e-6, 0}, .radius = 50e-6, .material = 0});
  w.add_wall({.point = {0, -49.9e-6, 0}, .normal = {0, 1, 0}, .material = 0});
  w.add_body({.members = {m0, m1}});
  w.initialize();
  const RigidBody& body = w.bodies()[0];
  const double delta = 1e-6;
  const double fn =
      4.0 / 3.0 * w.pair_params(0, 0).youngs_modulus * std::sqrt(25e-6) * std::pow(delta, 1.5);
  EXPECT_NEAR(body.contact_force_from_free.y(), -fn, 1e-9 * fn);
  const double wall_delta = 0.1e-6;
  const double fw =
      4.0 / 3.0 * w.pair_params(0, 0).youngs_modulus * std::sqrt(50e-6) * std::pow(wall_delta, 1.5);
  EXPECT_NEAR(body.contact_force.y(), -fn + 2 * fw, 1e-8 * fn);  // both members touch the wall
  EXPECT_EQ(w.contacts().size(), 3u);
}

TEST(ContactHistory, ExportRestoreRoundTrip) {
  World w(glass_table(), params(1e-9));
  w.add_particle({.position = {0, 0, 0}, .velocity = {0.05, 0, 0}, .radius = 50e-6, .material = 0});
  w.add_particle({.position = {0, 99.5e-6, 0}, .radius = 50e-6, .material = 0});
  w.add_wall({.point = {0, -49.5e-6, 0}, .normal = {0, 1, 0}, .material = 0});
  w.initialize();
  w.run(20);
  const auto history = w.contact_history();
  ASSERT_EQ(history.size(), 2u);
  EXPECT_EQ(history[0].i, 0);
  EXPECT_EQ(history[0].j, 1);
  EXPECT_EQ(history[1].j, wall_partner(0));
  EXPECT_GT(history[1].xi.norm(), 0.0);

  World copy(glass_table(), params(1e-9));
  copy.add_particle({.radius = 50e-6, .material = 0});
  copy.add_particle({.radius = 50e-6, .material = 0});
  copy.add_wall({.point = {0, -49.5e-6, 0}, .normal = {0, 1, 0}, .material = 0});
  copy.mutable_particles() = w.particles();
  copy.restore_contact_history(history);
  copy.set_clock(w.step_count(), w.time());
  copy.resume();
  w.run(30);
  copy.run(30);
  EXPECT_EQ(copy.step_count(), w.step_count());
  EXPECT_EQ(copy.time(), w.time());
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(copy.particles().position[i], w.particles().position[i]);
    EXPECT_EQ(copy.particles().angular_velocity[i], w.particles().angular_velocity[i]);
  }
  const auto h2 = copy.contact_history();
  ASSERT_EQ(h2.size(), w.contact_history().size());
  EXPECT_EQ(h2[1].xi, w.contact_history()[1].xi);
}

}  // namespace
}  // namespace gsx::dem

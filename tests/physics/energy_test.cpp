// Total energy (kinetic + elastic) of many elastic, frictionless collisions is conserved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "physics_scenes.hpp"

namespace gsx::dem::physics {
namespace {

TEST(EnergyConservation, ElasticFrictionlessGasInAClosedBox) {
  const double l = 1e-3;
  WorldParams p;
  p.box = {{0, 0, 0}, {l, l, l}, {false, false, false}};
  p.timestep = 2e-9;
  p.skin = 10e-6;
  p.threads = 1;
  World w(glass_table(1.0, 0.0), p);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const int side = 5;
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j) {
      for (int k = 0; k < side; ++k) {
        const Vec3 x{(i + 0.5) * l / side, (j + 0.5) * l / side, (k + 0.5) * l / side};
        w.add_particle({.position = x,
                        .velocity = {0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)},
                        .radius = 90e-6 + 8e-6 * u(rng)});
      }
    }
  }
  const Vec3 normals[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  for (const Vec3& n : normals) {
    w.add_wall({.point = Vec3::Zero(), .normal = n, .material = 0, .frictional = false});
    w.add_wall({.point = Vec3::Constant(l), .normal = -n, .material = 0, .frictional = false});
  }
  w.initialize();
  const double e0 = w.kinetic_energy() + w.elastic_energy();
  double worst = 0;
  std::uint64_t contact_steps = 0, collisions = 0;
  std::size_t previous = 0;
  for (int s = 0; s < 50000; ++s) {
    w.step();
    const std::size_t now = w.contacts().size();
    contact_steps += now;
    if (now > previous) collisions += now - previous;  // a lower bound on contacts begun
    previous = now;
    const double e = w.kinetic_energy() + w.elastic_energy();
    worst = std::max(worst, std::abs(e - e0) / e0);
  }
  // Many collisions, each resolved by ~100 steps.
  EXPECT_GT(collisions, 200u);
  EXPECT_LT(worst, 1e-6);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3e", worst);
  ::testing::Test::RecordProperty("max_relative_energy_error", buffer);
  ::testing::Test::RecordProperty("collisions_at_least", std::to_string(collisions));
  ::testing::Test::RecordProperty("contact_steps", std::to_string(contact_steps));
}

}  // namespace
}  // namespace gsx::dem::physics

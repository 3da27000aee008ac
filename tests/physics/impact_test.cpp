// Head-on impacts against Hertz theory (e = 1) and the restitution coefficient (e < 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "physics_scenes.hpp"

namespace gsx::dem::physics {
namespace {

struct ImpactResult {
  double max_overlap = 0, max_force = 0, duration = 0;
  double v_before = 0, v_after = 0;  // relative normal velocity (approach < 0)
};

// Two spheres (or a sphere and a wall) approaching along y at relative speed v.
ImpactResult run_impact(bool wall, double restitution, double v, double dt) {
  const double r = 60e-6;
  WorldParams p;
  p.box = {{-1e-3, -1e-3, -1e-3}, {1e-3, 1e-3, 1e-3}, {false, false, false}};
  p.timestep = dt;
  p.skin = 5e-6;
  p.threads = 1;
  World w(glass_table(restitution, 0.5), p);
  const double gap = 0.5e-6;
  if (wall) {
    w.add_particle({.position = {0, r + gap, 0}, .velocity = {0, -v, 0}, .radius = r});
    w.add_wall({.point = {0, 0, 0}, .normal = {0, 1, 0}, .material = 0});
  } else {
    w.add_particle({.position = {0, r + gap / 2, 0}, .velocity = {0, -v / 2, 0}, .radius = r});
    w.add_particle({.position = {0, -r - gap / 2, 0}, .velocity = {0, v / 2, 0}, .radius = r});
  }
  w.initialize();
  const auto relative = [&] {
    return wall ? w.particles().velocity[0].y()
                : w.particles().velocity[0].y() - w.particles().velocity[1].y();
  };
  ImpactResult out;
  out.v_before = relative();
  std::uint64_t touching = 0;
  bool started = false;
  for (int s = 0; s < 200000; ++s) {
    w.step();
    const auto contacts = w.contacts();
    if (!contacts.empty()) {
      started = true;
      ++touching;
      out.max_overlap = std::max(out.max_overlap, contacts[0].overlap);
      out.max_force = std::max(out.max_force, contacts[0].fn);
    } else if (started) {
      break;
    }
  }
  out.duration = static_cast<double>(touching) * dt;
  out.v_after = relative();
  return out;
}

void expect_hertz(bool wall) {
  const double r = 60e-6, v = 0.2;
  const double y_eff = equivalent_youngs_modulus(kGlass, kGlass);
  const double r_eff = wall ? r : r / 2;
  const double m_eff = wall ? sphere_mass(r) : sphere_mass(r) / 2;
  const HertzImpact theory = hertz_impact(y_eff, r_eff, m_eff, v);
  const double dt = theory.duration / 400;
  const ImpactResult got = run_impact(wall, 1.0, v, dt);
  EXPECT_NEAR(got.max_overlap / theory.max_overlap, 1.0, 0.01);
  EXPECT_NEAR(got.max_force / theory.max_force, 1.0, 0.01);
  EXPECT_NEAR(got.duration / theory.duration, 1.0, 0.01);
  EXPECT_NEAR(-got.v_after / got.v_before, 1.0, 1e-6);
  ::testing::Test::RecordProperty("max_overlap_ratio",
                                  std::to_string(got.max_overlap / theory.max_overlap));
  ::testing::Test::RecordProperty("max_force_ratio",
                                  std::to_string(got.max_force / theory.max_force));
  ::testing::Test::RecordProperty("duration_ratio", std::to_string(got.duration / theory.duration));
}

TEST(HertzImpact, SphereSphereElastic) {
  expect_hertz(false);
}
TEST(HertzImpact, SphereWallElastic) {
  expect_hertz(true);
}

class Restitution : public ::testing::TestWithParam<double> {};

TEST_P(Restitution, MeasuredEqualsInputWithinOnePercent) {
  const double e = GetParam();
  // The paper's resolution: 15 ns for two 60 um spheres at 0.2 m/s (~36 steps of contact).
  for (bool wall : {false, true}) {
    const ImpactResult got = run_impact(wall, e, 0.2, 15e-9);
    const double measured = -got.v_after / got.v_before;
    EXPECT_NEAR(measured / e, 1.0, 0.01) << (wall ? "wall" : "sphere") << " e=" << e;
    ::testing::Test::RecordProperty(wall ? "measured_e_wall" : "measured_e_sphere",
                                    std::to_string(measured));
  }
}

INSTANTIATE_TEST_SUITE_P(PaperAndBounds, Restitution, ::testing::Values(0.5, 0.87, 1.0));

}  // namespace
}  // namespace gsx::dem::physics

// Oblique impact of a sphere on a frictional wall.
// Gross sliding (large tangential/normal velocity ratio): rigid-body impulse theory gives
//   dv_t = -mu (1 + e) |v_n|,   w = (5/2) mu (1 + e) |v_n| / r   (I = 2/5 m r^2),
// valid while v_t / |v_n| > (7/2) mu (1 + e). Small ratios: the contact sticks and the
// tangential force reverses during the impact (Maw, Barber & Fawcett 1976).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "physics_scenes.hpp"

namespace gsx::dem::physics {
namespace {

struct ObliqueRun {
  Vec3 v_after, w_after;
  std::vector<double> ft_x;  // tangential force on the sphere along x, per contact step
  std::vector<bool> stuck;   // |F_t| < mu |F_n| (strictly), per contact step
};

ObliqueRun run_oblique(double vt, double vn, double e, double mu, double dt) {
  const double r = 60e-6;
  WorldParams p;
  p.box = {{-1e-3, -1e-3, -1e-3}, {1e-3, 1e-3, 1e-3}, {false, false, false}};
  p.timestep = dt;
  p.skin = 5e-6;
  p.threads = 1;
  World w(glass_table(e, mu), p);
  w.add_particle({.position = {0, r + 0.2e-6, 0}, .velocity = {vt, -vn, 0}, .radius = r});
  w.add_wall({.point = {0, 0, 0}, .normal = {0, 1, 0}, .material = 0, .frictional = true});
  w.initialize();
  ObliqueRun out;
  bool started = false;
  for (int s = 0; s < 100000; ++s) {
    w.step();
    const auto c = w.contacts();
    if (c.empty()) {
      if (started) break;
      continue;
    }
    started = true;
    out.ft_x.push_back(c[0].force.x());
    out.stuck.push_back(c[0].ft < mu * std::abs(c[0].fn) * (1 - 1e-9));
  }
  out.v_after = w.particles().velocity[0];
  out.w_after = w.particles().angular_velocity[0];
  return out;
}

TEST(ObliqueImpact, GrossSlidingFollowsImpulseTheory) {
  const double r = 60e-6, vn = 0.2, vt = 0.6, mu = 0.3;
  for (double e : {1.0, 0.87}) {
    const ObliqueRun got = run_oblique(vt, vn, e, mu, 2e-9);
    const double e_measured = got.v_after.y() / vn;
    EXPECT_NEAR(e_measured, e, 0.01 * e);
    const double dvt = got.v_after.x() - vt;
    const double expected_dvt = -mu * (1 + e) * vn;
    EXPECT_NEAR(dvt / expected_dvt, 1.0, 0.01) << "e=" << e;
    const double expected_w = -2.5 * mu * (1 + e) * vn / r;  // spin about -z for motion along +x
    EXPECT_NEAR(got.w_after.z() / expected_w, 1.0, 0.01) << "e=" << e;
    const std::string tag = e == 1.0 ? "e1" : "e087";
    ::testing::Test::RecordProperty("dvt_ratio_" + tag, std::to_string(dvt / expected_dvt));
    ::testing::Test::RecordProperty("spin_ratio_" + tag,
                                    std::to_string(got.w_after.z() / expected_w));
    EXPECT_EQ(got.w_after.x(), 0.0);
    // Sliding all along: no step sticks.
    for (bool s : got.stuck) EXPECT_FALSE(s);
  }
}

TEST(ObliqueImpact, SmallAnglesStickAndTheTangentialForceReverses) {
  const double vn = 0.2, vt = 0.02, mu = 0.5;
  const ObliqueRun got = run_oblique(vt, vn, 1.0, mu, 2e-9);
  ASSERT_GT(got.ft_x.size(), 50u);
  int stuck = 0;
  for (bool s : got.stuck) stuck += s;
  EXPECT_GT(stuck, static_cast<int>(got.ft_x.size()) / 2);
  // The force first opposes the sliding (F_t,x < 0), then the stretched spring pushes back.
  EXPECT_LT(got.ft_x[got.ft_x.size() / 10], 0.0);
  bool reversed = false;
  for (double f : got.ft_x) reversed = reversed || f > 0;
  EXPECT_TRUE(reversed);
  // With the reversal the sphere leaves with less tangential speed lost than gross sliding
  // would take, and spinning the rolling way.
  EXPECT_GT(got.v_after.x(), vt - mu * 2 * vn);
  EXPECT_LT(got.w_after.z(), 0.0);
}

}  // namespace
}  // namespace gsx::dem::physics

// The evaluator against the formulas of eqs. (3)-(8), written out independently here.
#include "gsx/dem/hertz_history.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gsx::dem {
namespace {

HertzHistoryParams glass_params(double e, double mu) {
  const Material glass{65e9, 0.25, 2900};
  return make_hertz_history_params(glass, glass, {e, mu});
}

ContactKinematics kinematics(double overlap, Vec3 velocity) {
  ContactKinematics c;
  c.normal = Vec3::UnitY();
  c.overlap = overlap;
  c.velocity = velocity;
  c.spin_velocity = Vec3::Zero();
  c.radius = 30e-6;
  c.mass = 1e-9;
  return c;
}

TEST(HertzHistory, ElasticNormalForceIsHertz) {
  const HertzHistoryParams p = glass_params(1.0, 0.5);
  Vec3 xi = Vec3::Zero();
  const double delta = 1e-7;
  const ContactForce f = evaluate_hertz_history(p, kinematics(delta, {0, -0.1, 0}), 1e-9, true, xi);
  const double hertz = 4.0 / 3.0 * p.youngs_modulus * std::sqrt(30e-6) * std::pow(delta, 1.5);
  EXPECT_NEAR(f.normal, hertz, 1e-12 * hertz);
  EXPECT_NEAR(f.force.y(), hertz, 1e-12 * hertz);
  EXPECT_EQ(f.force.x(), 0.0);
  EXPECT_NEAR(f.kn, 4.0 / 3.0 * p.youngs_modulus * std::sqrt(30e-6 * delta), 1e-6);
  EXPECT_NEAR(f.kt, 8.0 * p.shear_modulus * std::sqrt(30e-6 * delta), 1e-6);
}

TEST(HertzHistory, NormalDampingOpposesApproach) {
  const HertzHistoryParams p = glass_params(0.5, 0.5);
  Vec3 xi = Vec3::Zero();
  const double delta = 1e-7;
  const double vn = -0.2;  // approaching
  const ContactForce f = evaluate_hertz_history(p, kinematics(delta, {0, vn, 0}), 1e-9, true, xi);
  const double sqrt_rd = std::sqrt(30e-6 * delta);
  const double cn = damping_prefactor(0.5) * std::sqrt(2 * p.youngs_modulus * 1e-9 * sqrt_rd);
  EXPECT_NEAR(f.normal, f.kn * delta - cn * vn, 1e-12 * f.normal);
  EXPECT_GT(f.normal, f.kn * delta);
}

TEST(HertzHistory, StickingSpringAccumulatesWithDamping) {
  const HertzHistoryParams p = glass_params(0.87, 0.5);
  const double dt = 1e-9;
  const Vec3 v{1e-4, 0, 0};  // slow tangential motion: sticks
  Vec3 xi = Vec3::Zero();
  ContactForce f;
  for (int s = 0; s < 3; ++s) f = evaluate_hertz_history(p, kinematics(1e-7, v), dt, true, xi);
  EXPECT_NEAR(xi.x(), 3 * 1e-4 * dt, 1e-25);
  const double ct =
      damping_prefactor(0.87) * std::sqrt(8 * p.shear_modulus * 1e-9 * std::sqrt(30e-6 * 1e-7));
  EXPECT_FALSE(f.sliding);
  EXPECT_NEAR(f.tangential.x(), -f.kt * xi.x() - ct * v.x(), 1e-15);
  EXPECT_LT(f.tangential.norm(), 0.5 * std::abs(f.normal));
}

TEST(HertzHistory, SlidingCapsAtMuFnAndTruncatesTheSpring) {
  const HertzHistoryParams p = glass_params(0.87, 0.3);
  Vec3 xi{1e-6, 0, 2e-6};  // far beyond the Coulomb limit
  const ContactForce f = evaluate_hertz_history(p, kinematics(1e-7, {0, -0.01, 0}), 1e-9, true, xi);
  EXPECT_TRUE(f.sliding);
  EXPECT_NEAR(f.tangential.norm(), 0.3 * std::abs(f.normal), 1e-12 * std::abs(f.normal));
  // The force points against xi, and xi = -F_t / k_t afterwards.
  EXPECT_LT(f.tangential.x(), 0);
  EXPECT_LT(f.tangential.z(), 0);
  EXPECT_NEAR((xi + f.tangential / f.kt).norm(), 0.0, 1e-20);
  EXPECT_NEAR(f.tangential.z() / f.tangential.x(), 2.0, 1e-12);
}

TEST(HertzHistory, HistoryIsProjectedOntoTheTangentPlane) {
  const HertzHistoryParams p = glass_params(1.0, 0.5);
  Vec3 xi{1e-9, 1e-9, 0};  // has a component along the current normal (y)
  evaluate_hertz_history(p, kinematics(1e-7, Vec3::Zero()), 1e-9, true, xi);
  EXPECT_EQ(xi.y(), 0.0);
  EXPECT_DOUBLE_EQ(xi.x(), 1e-9);
}

TEST(HertzHistory, SetupEvaluationDoesNotAdvanceHistory) {
  const HertzHistoryParams p = glass_params(1.0, 0.5);
  Vec3 xi = Vec3::Zero();
  evaluate_hertz_history(p, kinematics(1e-7, {1e-3, 0, 0}), 1e-9, false, xi);
  EXPECT_EQ(xi, Vec3::Zero());
}

TEST(HertzHistory, NoFrictionMeansNoTangentialForce) {
  const HertzHistoryParams p = glass_params(0.87, 0.0);
  Vec3 xi{1e-9, 0, 0};
  const ContactForce f = evaluate_hertz_history(p, kinematics(1e-7, {1, -0.1, 0}), 1e-9, true, xi);
  EXPECT_EQ(f.tangential, Vec3::Zero());
  EXPECT_EQ(xi, Vec3::Zero());
  EXPECT_EQ(f.force.x(), 0.0);
}

TEST(HertzHistory, SpinContributesToTheTangentialVelocity) {
  const HertzHistoryParams p = glass_params(1.0, 0.5);
  ContactKinematics c = kinematics(1e-7, Vec3::Zero());
  c.spin_velocity = {2e-4, 0, 0};
  Vec3 xi = Vec3::Zero();
  evaluate_hertz_history(p, c, 1e-9, true, xi);
  EXPECT_DOUBLE_EQ(xi.x(), 2e-13);
}

}  // namespace
}  // namespace gsx::dem

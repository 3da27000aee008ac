// The batched pair path (src/contact_batch.hpp) against the scalar path the walls use
// (evaluate_hertz_history): one law (contact_law) under both, so for the same geometry the two
// give the same bits; on random contacts that stick, slide and have no friction they agree to
// the rounding of the geometry each computes. And a lane's result does not depend on what the
// other lanes hold (the property that keeps 1 and 2 threads bit-identical).
#include "contact_batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "gsx/dem/hertz_history.hpp"

namespace gsx::dem {
namespace {

using detail::ContactBatch;
using detail::kContactBatch;

struct RandomContact {
  Vec3 d, velocity, spin_i, spin_j, xi;
  double radius_i = 0, radius_j = 0, mass = 0;
  HertzHistoryParams params;
};

RandomContact random_contact(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> radius(45e-6, 75e-6);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  // -> Vec3: an Eigen product expression would outlive the temporary it refers to.
  const auto vec = [&](double scale) -> Vec3 {
    const double x = unit(rng), y = unit(rng), z = unit(rng);
    return Vec3(x, y, z) * scale;
  };
  RandomContact c;
  c.radius_i = radius(rng);
  c.radius_j = radius(rng);
  // Overlaps up to 1% of the radii sum, in a random direction.
  const double dist = (c.radius_i + c.radius_j) * (1.0 - 0.01 * fraction(rng));
  c.d = vec(1.0).normalized() * dist;
  c.velocity = vec(0.05);
  c.spin_i = vec(500.0);
  c.spin_j = vec(500.0);
  // Histories from nothing to well past the Coulomb cap, so both branches of the law run.
  c.xi = vec(3e-6 * fraction(rng));
  c.mass = 1e-9 * (0.5 + fraction(rng));
  c.params.youngs_modulus = 3.6e10;
  c.params.shear_modulus = 1.3e10;
  c.params.damping_prefactor = 0.04;
  c.params.friction = fraction(rng) < 0.1 ? 0.0 : 0.5;
  c.params.tangential_damping_ratio = 0.85;
  return c;
}

void put(ContactBatch& b, int l, const RandomContact& c) {
  for (int a = 0; a < 3; ++a) {
    b.d[a][l] = c.d[a];
    b.velocity[a][l] = c.velocity[a];
    b.spin_i[a][l] = c.spin_i[a];
    b.spin_j[a][l] = c.spin_j[a];
    b.xi[a][l] = c.xi[a];
  }
  b.radius_i[l] = c.radius_i;
  b.radius_j[l] = c.radius_j;
  b.mass[l] = c.mass;
  b.youngs[l] = c.params.youngs_modulus;
  b.shear[l] = c.params.shear_modulus;
  b.damping[l] = c.params.damping_prefactor;
  b.friction[l] = c.params.friction;
  b.damping_ratio[l] = c.params.tangential_damping_ratio;
}

// Relative 1e-9: the two compute delta = r_i + r_j - |d| with different roundings (|d| by Eigen
// or by hand, with or without fused multiply-adds), and the cancellation magnifies one ulp of
// r_i + r_j to ~1e-12 of a small overlap; a wrong term in the law would be off by order one.
void expect_close(const Vec3& expected, double x, double y, double z, double scale,
                  const char* what) {
  EXPECT_NEAR(x, expected.x(), 1e-9 * scale) << what;
  EXPECT_NEAR(y, expected.y(), 1e-9 * scale) << what;
  EXPECT_NEAR(z, expected.z(), 1e-9 * scale) << what;
}

class ContactBatchLaw : public ::testing::TestWithParam<bool> {};

TEST_P(ContactBatchLaw, MatchesTheScalarLawForEveryLane) {
  const bool update_history = GetParam();
  const double dt = 15e-9;
  std::mt19937_64 rng(7);
  int sliding = 0, sticking = 0;
  for (int round = 0; round < 200; ++round) {
    ContactBatch batch;
    RandomContact contacts[kContactBatch];
    for (int l = 0; l < kContactBatch; ++l) {
      contacts[l] = random_contact(rng);
      put(batch, l, contacts[l]);
    }
    detail::evaluate_contact_batch(batch, dt, update_history);
    for (int l = 0; l < kContactBatch; ++l) {
      const RandomContact& c = contacts[l];
      ContactKinematics k;
      const double dist = c.d.norm();
      k.normal = c.d / dist;
      k.overlap = c.radius_i + c.radius_j - dist;
      const double ai = c.radius_i - 0.5 * k.overlap;
      const double aj = c.radius_j - 0.5 * k.overlap;
      k.velocity = c.velocity;
      k.spin_velocity = k.normal.cross(ai * c.spin_i + aj * c.spin_j);
      k.radius = equivalent_radius(c.radius_i, c.radius_j);
      k.mass = c.mass;
      Vec3 xi = c.xi;
      const ContactForce f = evaluate_hertz_history(c.params, k, dt, update_history, xi);
      (f.sliding ? sliding : sticking) += 1;
      const double force_scale = std::abs(f.normal) + f.tangential.norm();
      expect_close(f.force, batch.force[0][l], batch.force[1][l], batch.force[2][l], force_scale,
                   "force");
      expect_close(xi, batch.xi[0][l], batch.xi[1][l], batch.xi[2][l], 1e-6, "history");
      const Vec3 arm = k.normal.cross(f.tangential);
      expect_close(-ai * arm, batch.torque_i[0][l], batch.torque_i[1][l], batch.torque_i[2][l],
                   force_scale * 1e-4, "torque on i");
      expect_close(-aj * arm, batch.torque_j[0][l], batch.torque_j[1][l], batch.torque_j[2][l],
                   force_scale * 1e-4, "torque on j");
      EXPECT_NEAR(batch.overlap[l], k.overlap, 1e-9 * k.overlap);
      EXPECT_NEAR(batch.normal_force[l], f.normal, 1e-9 * force_scale);
      EXPECT_NEAR(batch.tangential_force2[l], f.tangential.squaredNorm(),
                  1e-9 * force_scale * force_scale);
    }
  }
  // The random contacts exercised both regimes of the Coulomb cap.
  EXPECT_GT(sliding, 100);
  EXPECT_GT(sticking, 100);
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutHistoryUpdate, ContactBatchLaw, ::testing::Bool());

TEST(ContactBatch, ALaneDoesNotDependOnItsNeighbours) {
  std::mt19937_64 rng(11);
  const RandomContact probe = random_contact(rng);
  ContactBatch alone;
  for (int l = 0; l < kContactBatch; ++l) put(alone, l, probe);
  detail::evaluate_contact_batch(alone, 15e-9, true);
  for (int lane = 0; lane < kContactBatch; ++lane) {
    ContactBatch mixed;
    for (int l = 0; l < kContactBatch; ++l) put(mixed, l, l == lane ? probe : random_contact(rng));
    detail::evaluate_contact_batch(mixed, 15e-9, true);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(std::memcmp(&alone.force[a][0], &mixed.force[a][lane], sizeof(double)), 0);
      EXPECT_EQ(std::memcmp(&alone.xi[a][0], &mixed.xi[a][lane], sizeof(double)), 0);
      EXPECT_EQ(std::memcmp(&alone.torque_i[a][0], &mixed.torque_i[a][lane], sizeof(double)), 0);
    }
  }
}

// Contacts whose geometry has one rounding only: the normal along y and |d| a power of two, so
// both paths see the same n, delta, lever arms and spin term, and must give the same bits.
TEST(ContactBatch, GivesTheBitsOfTheScalarPathForTheSameGeometry) {
  std::mt19937_64 rng(3);
  int sliding = 0;
  for (int round = 0; round < 50; ++round) {
    ContactBatch batch;
    RandomContact contacts[kContactBatch];
    for (int l = 0; l < kContactBatch; ++l) {
      RandomContact& c = contacts[l];
      c = random_contact(rng);
      c.d = Vec3(0.0, std::ldexp(1.0, -13), 0.0);  // 122 um, between 90 and 150 um
      c.radius_i = 0.5 * c.d.y() * (1.0 + 0.004 * (l + 1));
      c.radius_j = 0.5 * c.d.y() * (1.0 + 0.002 * (l + 1));
      c.spin_j = Vec3::Zero();
      put(batch, l, c);
    }
    detail::evaluate_contact_batch(batch, 15e-9, true);
    for (int l = 0; l < kContactBatch; ++l) {
      const RandomContact& c = contacts[l];
      ContactKinematics k;
      k.normal = Vec3::UnitY();
      k.overlap = c.radius_i + c.radius_j - c.d.y();
      const double ai = c.radius_i - 0.5 * k.overlap;
      k.velocity = c.velocity;
      k.spin_velocity = k.normal.cross(ai * c.spin_i);
      k.radius = c.radius_i * c.radius_j / (c.radius_i + c.radius_j);
      k.mass = c.mass;
      Vec3 xi = c.xi;
      const ContactForce f = evaluate_hertz_history(c.params, k, 15e-9, true, xi);
      sliding += f.sliding;
      for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(f.force[a], batch.force[a][l]) << "lane " << l << " axis " << a;
        EXPECT_EQ(xi[a], batch.xi[a][l]) << "lane " << l << " axis " << a;
      }
      EXPECT_EQ(f.normal, batch.normal_force[l]);
      EXPECT_EQ(f.tangential.squaredNorm(), batch.tangential_force2[l]);
    }
  }
  EXPECT_GT(sliding, 20);
}

}  // namespace
}  // namespace gsx::dem

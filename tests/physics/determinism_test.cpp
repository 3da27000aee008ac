// Bit-identical results: 1 vs 2 and 3 threads, different neighbour-rebuild schedules (skins), and a
// run stopped, restored into a fresh World and continued vs one never stopped.
#include <gtest/gtest.h>

#include <cstring>

#include "physics_scenes.hpp"

namespace gsx::dem::physics {
namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_identical(const World& a, const World& b) {
  const Particles& p = a.particles();
  const Particles& q = b.particles();
  EXPECT_TRUE(same_bits(p.position, q.position));
  EXPECT_TRUE(same_bits(p.velocity, q.velocity));
  EXPECT_TRUE(same_bits(p.angular_velocity, q.angular_velocity));
  EXPECT_TRUE(same_bits(p.force, q.force));
  EXPECT_TRUE(same_bits(p.torque, q.torque));
  EXPECT_TRUE(same_bits(p.image, q.image));
  ASSERT_EQ(a.bodies().size(), b.bodies().size());
  for (std::size_t k = 0; k < a.bodies().size(); ++k) {
    EXPECT_EQ(std::memcmp(&a.bodies()[k].position, &b.bodies()[k].position, sizeof(Vec3)), 0);
    EXPECT_EQ(std::memcmp(&a.bodies()[k].contact_force_from_free,
                          &b.bodies()[k].contact_force_from_free, sizeof(Vec3)),
              0);
  }
  const auto ha = a.contact_history();
  const auto hb = b.contact_history();
  ASSERT_EQ(ha.size(), hb.size());
  for (std::size_t c = 0; c < ha.size(); ++c) {
    EXPECT_EQ(ha[c].i, hb[c].i);
    EXPECT_EQ(ha[c].j, hb[c].j);
    EXPECT_EQ(std::memcmp(&ha[c].xi, &hb[c].xi, sizeof(Vec3)), 0);
  }
  EXPECT_EQ(a.time(), b.time());
}

constexpr int kSteps = 600;

// Runs the dense scene with 1 and with `threads` threads, expects the same bits, and returns
// the one-thread world.
World run_and_compare_with_one_thread(int threads) {
  World one = dense_world(1, 10e-6);
  World other = dense_world(threads, 10e-6);
  one.initialize();
  other.initialize();
  EXPECT_EQ(other.threads(), threads);
  one.run(kSteps);
  other.run(kSteps);
  expect_identical(one, other);
  return one;
}

TEST(Determinism, OneAndTwoThreadsAreBitIdentical) {
  const World one = run_and_compare_with_one_thread(2);
  EXPECT_GT(one.contacts().size(), 500u);  // a contact-rich scene
}

// Three threads on two cores: the threads' blocks follow their measured speed (force_split.hpp),
// so they differ from run to run and between the two phases; the bits must not.
TEST(Determinism, OneAndThreeThreadsAreBitIdentical) {
  run_and_compare_with_one_thread(3);
}

TEST(Determinism, IndependentOfNeighbourRebuildTiming) {
  World tight = dense_world(2, 1.5e-6);
  World loose = dense_world(2, 25e-6);
  tight.initialize();
  loose.initialize();
  tight.run(kSteps);
  loose.run(kSteps);
  EXPECT_GT(tight.neighbor_builds(), loose.neighbor_builds() + 3);
  expect_identical(tight, loose);
}

TEST(Determinism, RestoredRunContinuesBitIdentically) {
  World straight = dense_world(2, 10e-6);
  World first = dense_world(1, 10e-6);
  straight.initialize();
  first.initialize();
  straight.run(kSteps);
  first.run(kSteps / 2);
  // What a checkpoint holds, copied into a World built afresh from the same description.
  World resumed = dense_world(2, 10e-6);
  resumed.mutable_particles() = first.particles();
  resumed.mutable_bodies() = first.bodies();
  resumed.restore_contact_history(first.contact_history());
  resumed.set_clock(first.step_count(), first.time());
  resumed.resume();
  resumed.run(kSteps - kSteps / 2);
  EXPECT_EQ(resumed.step_count(), straight.step_count());
  expect_identical(straight, resumed);
}

}  // namespace
}  // namespace gsx::dem::physics

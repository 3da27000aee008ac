// Continuing a sheared layer from a checkpoint is bit-identical to never stopping, with the
// drive spring, the servo load and the contact history in play, and whatever the thread count.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "gsx/dem/checkpoint_file.hpp"
#include "gsx/dem/layer.hpp"
#include "gsx/dem/world.hpp"

namespace gsx::dem {
namespace {

LayerSpec small_layer() {
  LayerSpec spec;
  spec.grain_count = 200;
  spec.length_x = 1.2e-3;
  spec.thickness_y = 0.6e-3;
  spec.depth_z = 0.6e-3;
  spec.seed = 11;
  return spec;
}

ConsolidationParams quick_consolidation() {
  ConsolidationParams c;
  c.max_duration = 8e-4;  // compressed and loaded; full equilibrium is not needed here
  return c;
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

bool same_bits(const LayerSample& a, const LayerSample& b) {
  const double x[] = {a.time,
                      a.shear_displacement,
                      a.shear_force,
                      a.normal_force,
                      a.mu,
                      a.force_ratio,
                      a.thickness,
                      a.porosity,
                      a.kinetic_energy,
                      a.coordination,
                      a.plate_velocity_x};
  const double y[] = {b.time,
                      b.shear_displacement,
                      b.shear_force,
                      b.normal_force,
                      b.mu,
                      b.force_ratio,
                      b.thickness,
                      b.porosity,
                      b.kinetic_energy,
                      b.coordination,
                      b.plate_velocity_x};
  return a.step == b.step && std::memcmp(x, y, sizeof x) == 0;
}

void expect_identical(const ShearedLayer& a, const ShearedLayer& b) {
  const Particles& p = a.world().particles();
  const Particles& q = b.world().particles();
  EXPECT_EQ(a.world().step_count(), b.world().step_count());
  EXPECT_TRUE(same_bits(p.position, q.position));
  EXPECT_TRUE(same_bits(p.velocity, q.velocity));
  EXPECT_TRUE(same_bits(p.angular_velocity, q.angular_velocity));
  EXPECT_TRUE(same_bits(p.force, q.force));
  const auto ha = a.world().contact_history();
  const auto hb = b.world().contact_history();
  ASSERT_EQ(ha.size(), hb.size());
  for (std::size_t k = 0; k < ha.size(); ++k) {
    EXPECT_EQ(ha[k].i, hb[k].i);
    EXPECT_EQ(ha[k].j, hb[k].j);
    EXPECT_EQ(std::memcmp(&ha[k].xi, &hb[k].xi, sizeof(Vec3)), 0);
  }
  EXPECT_TRUE(same_bits(a.sample(), b.sample()));
}

class LayerCheckpoint : public ::testing::TestWithParam<bool> {};

TEST_P(LayerCheckpoint, ResumeIsBitIdenticalToNeverStopping) {
  const bool drive_spring = GetParam();
  const auto path = std::filesystem::temp_directory_path() /
                    ("gsx_layer_checkpoint_" + std::to_string(::getpid()) + ".ckpt");
  ShearParams shear;
  shear.velocity = 0.05;
  shear.drive_stiffness = drive_spring ? 2e3 : 0;
  shear.sample_interval = 100 * 15e-9;

  ShearedLayer straight = ShearedLayer::pack(small_layer(), 1);
  straight.consolidate(LayerLoad{}, quick_consolidation());
  straight.start_shear(shear);
  std::vector<LayerSample> rows_straight;
  LayerCallbacks record;
  record.on_sample = [&](const LayerSample& s) { rows_straight.push_back(s); };
  straight.advance(1500, record);
  straight.save(path);
  straight.advance(1500, record);

  // Resumed on two threads from the checkpoint written at step 1500 of the shear.
  ShearedLayer resumed = ShearedLayer::load(path, 2);
  std::filesystem::remove(path);
  ASSERT_EQ(resumed.phase(), LayerPhase::kShearing);
  std::vector<LayerSample> rows_resumed;
  LayerCallbacks record_resumed;
  record_resumed.on_sample = [&](const LayerSample& s) { rows_resumed.push_back(s); };
  resumed.advance(1500, record_resumed);

  expect_identical(straight, resumed);
  ASSERT_EQ(rows_resumed.size(), 15u);
  ASSERT_EQ(rows_straight.size(), 30u);
  for (std::size_t k = 0; k < rows_resumed.size(); ++k) {
    EXPECT_TRUE(same_bits(rows_straight[15 + k], rows_resumed[k])) << "row " << k;
  }
  // The plate moved and the gouge carried load: the comparison was not of a frozen system.
  // (Through the drive spring the plate may first recoil, so only |displacement| is checked.)
  EXPECT_GT(std::abs(rows_resumed.back().shear_displacement), 0.0);
  EXPECT_GT(rows_resumed.back().normal_force, 0.0);
  EXPECT_GT(resumed.world().contact_history().size(), 100u);
}

INSTANTIATE_TEST_SUITE_P(DisplacementAndSpring, LayerCheckpoint, ::testing::Values(false, true));

// change_shear, the velocity step of a continued run (experiment/continuation.hpp): changing
// nothing changes no bit; a new velocity moves the plate at it from the next step; a new plate
// mass is the plate's and the checkpoint's; a drive spring's velocity cannot change.
TEST(LayerChangeShear, AVelocityStepMovesThePlateAtTheNewSpeedAndNoChangeChangesNoBit) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("gsx_layer_change_" + std::to_string(::getpid()) + ".ckpt");
  ShearParams shear;
  shear.velocity = 0.05;
  shear.sample_interval = 100 * 15e-9;
  ShearedLayer layer = ShearedLayer::pack(small_layer(), 1);
  layer.consolidate(LayerLoad{}, quick_consolidation());
  layer.start_shear(shear);
  layer.advance(1000);
  layer.save(path);

  ShearedLayer unchanged = ShearedLayer::load(path, 1);
  unchanged.change_shear(shear);
  unchanged.advance(500);
  layer.advance(500);
  expect_identical(layer, unchanged);

  ShearedLayer slower = ShearedLayer::load(path, 1);
  ShearParams slow = shear;
  slow.velocity = 0.02;
  slower.change_shear(slow, 3e-6);
  const double before = slower.sample().shear_displacement;
  slower.advance(500);
  EXPECT_NEAR(slower.sample().shear_displacement - before, 0.02 * 500 * 15e-9, 1e-15);
  EXPECT_EQ(slower.world().bodies()[1].mass, 3e-6);
  slower.save(path);
  const ShearedLayer reloaded = ShearedLayer::load(path, 1);
  std::filesystem::remove(path);
  EXPECT_EQ(reloaded.world().bodies()[1].mass, 3e-6);
  EXPECT_EQ(reloaded.shear_params().velocity, 0.02);

  ShearedLayer sprung = ShearedLayer::pack(small_layer(), 1);
  sprung.consolidate(LayerLoad{}, quick_consolidation());
  ShearParams spring = shear;
  spring.drive_stiffness = 2e3;
  sprung.start_shear(spring);
  spring.velocity = 0.02;
  EXPECT_THROW(sprung.change_shear(spring), std::invalid_argument);
  spring.velocity = shear.velocity;
  spring.drive_stiffness = 4e3;
  EXPECT_THROW(sprung.change_shear(spring), std::invalid_argument);
}

// perturb_gouge, the twins of a continued run: the gouge moves by at most the amplitude, the
// plates not at all, and a seed gives the same perturbation every time.
TEST(LayerPerturbation, MovesTheGougeByAtMostItsAmplitudeTheSameForASeed) {
  ShearedLayer layer = ShearedLayer::pack(small_layer(), 1);
  layer.consolidate(LayerLoad{}, quick_consolidation());
  ShearParams shear;
  shear.velocity = 0.05;
  layer.start_shear(shear);
  layer.advance(200);
  const auto path = std::filesystem::temp_directory_path() /
                    ("gsx_layer_perturb_" + std::to_string(::getpid()) + ".ckpt");
  layer.save(path);
  ShearedLayer a = ShearedLayer::load(path, 1);
  ShearedLayer b = ShearedLayer::load(path, 1);
  ShearedLayer c = ShearedLayer::load(path, 1);
  std::filesystem::remove(path);
  a.perturb_gouge(1e-12, 7);
  b.perturb_gouge(1e-12, 7);
  c.perturb_gouge(1e-12, 8);
  EXPECT_TRUE(same_bits(a.world().particles().position, b.world().particles().position));
  EXPECT_FALSE(same_bits(a.world().particles().position, c.world().particles().position));
  const auto& before = layer.world().particles().position;
  const auto& after = a.world().particles().position;
  double largest = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    const double moved = (after[i] - before[i]).cwiseAbs().maxCoeff();
    if (i < layer.spec().grain_count) {
      largest = std::max(largest, moved);
    } else {
      EXPECT_EQ(moved, 0.0) << "plate grain " << i;
    }
  }
  EXPECT_GT(largest, 0.5e-12);
  EXPECT_LE(largest, 1.0001e-12);
  EXPECT_THROW(a.perturb_gouge(1e-6, 1), std::invalid_argument);
}

TEST(LayerCheckpointFile, CorruptCheckpointIsRefused) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("gsx_layer_corrupt_" + std::to_string(::getpid()) + ".ckpt");
  ShearedLayer layer = ShearedLayer::pack(small_layer(), 1);
  layer.save(path);
  {
    std::FILE* f = std::fopen(path.c_str(), "r+b");
    ASSERT_NE(f, nullptr);
    std::fseek(f, 1000, SEEK_SET);
    std::fputc(0x5a, f);
    std::fclose(f);
  }
  EXPECT_THROW(ShearedLayer::load(path), CheckpointError);
  std::filesystem::resize_file(path, 100);
  EXPECT_THROW(ShearedLayer::load(path), CheckpointError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace gsx::dem

#include "gsx/dem/layer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "gsx/dem/rigid_body.hpp"
#include "gsx/dem/world.hpp"

namespace gsx::dem {
namespace {

LayerSpec tiny() {
  LayerSpec spec;
  spec.grain_count = 120;
  spec.length_x = 1.2e-3;
  spec.thickness_y = 0.5e-3;
  spec.depth_z = 0.5e-3;
  return spec;
}

std::string error_of(const LayerSpec& spec) {
  try {
    ShearedLayer::pack(spec, 1);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(LayerPack, GougeBetweenTwoPlatesAndTwoFrictionlessWalls) {
  const ShearedLayer layer = ShearedLayer::pack(tiny(), 1);
  const World& world = layer.world();
  const Particles& p = world.particles();
  ASSERT_EQ(world.bodies().size(), 2u);
  const RigidBody& bottom = world.bodies()[0];
  const RigidBody& top = world.bodies()[1];
  EXPECT_EQ(p.size(), 120 + bottom.members.size() + top.members.size());
  for (std::size_t i = 0; i < 120; ++i) EXPECT_TRUE(p.is_free(i));
  for (AxisMotion m : bottom.motion) EXPECT_EQ(m, AxisMotion::kFixed);
  EXPECT_EQ(top.motion[2], AxisMotion::kFixed);
  // Every gouge grain lies between the plates' grain layers.
  for (std::size_t i = 0; i < 120; ++i) {
    EXPECT_GE(p.position[i].y() - p.radius[i], bottom.position.y() + 0.5 * 150e-6);
    EXPECT_LE(p.position[i].y() + p.radius[i], top.position.y() - 0.5 * 150e-6);
  }
  ASSERT_EQ(world.walls().size(), 2u);
  for (const Wall& w : world.walls()) EXPECT_FALSE(w.frictional);
  EXPECT_TRUE(world.box().periodic[0]);
  EXPECT_FALSE(world.box().periodic[1]);
  // The default plate mass is the mass of its grains.
  double mass = 0;
  for (auto m : top.members) mass += p.mass[m];
  EXPECT_DOUBLE_EQ(top.mass, mass);
  EXPECT_EQ(layer.phase(), LayerPhase::kPacked);
}

TEST(LayerPack, LoosePackingIsTallerThanTheNominalThickness) {
  const ShearedLayer layer = ShearedLayer::pack(tiny(), 1);
  const LayerSample s = layer.sample();
  // 120 grains of 9.6133e-13 m^3 at solid fraction 0.25 over 1.2 x 0.5 mm^2: 0.77 mm of gouge,
  // plus d_max between the gouge box and the two grain-centre planes.
  EXPECT_NEAR(s.thickness, 120 * 9.61327e-13 / (0.25 * 1.2e-3 * 0.5e-3) + 150e-6, 1e-9);
  EXPECT_EQ(s.coordination, 0.0);
  EXPECT_EQ(s.normal_force, 0.0);
}

TEST(LayerPack, ConstantPressureLoadIsStressTimesArea) {
  ShearedLayer layer = ShearedLayer::pack(tiny(), 1);
  ConsolidationParams c;
  c.max_duration = 30e-9;  // two steps: only the load bookkeeping is tested here
  layer.consolidate(LayerLoad{LoadingProtocol::kConstantPressure, 2e6, 0}, c);
  EXPECT_DOUBLE_EQ(layer.load_force(), 2e6 * 1.2e-3 * 0.5e-3);
  EXPECT_EQ(layer.phase(), LayerPhase::kConsolidated);
}

TEST(LayerPack, ConstantForceLoadIsTheGivenForce) {
  ShearedLayer layer = ShearedLayer::pack(tiny(), 1);
  ConsolidationParams c;
  c.max_duration = 30e-9;
  layer.consolidate(LayerLoad{LoadingProtocol::kConstantForce, 0, 0.25}, c);
  EXPECT_DOUBLE_EQ(layer.load_force(), 0.25);
}

// The top plate's controller: held in x and descending until the gouge carries the load, then
// free in y under exactly the load; in the shear, pulled by the drive spring k (x_driver - x).
TEST(LayerPack, TopPlateDescendsThenCarriesTheLoadThenFollowsTheDrive) {
  ShearedLayer layer = ShearedLayer::pack(tiny(), 1);
  ConsolidationParams c;
  c.compression_speed = 5.0;
  c.max_duration = 0.2e-3;
  layer.consolidate(LayerLoad{LoadingProtocol::kConstantPressure, 500e3, 0}, c);
  const RigidBody& top = layer.world().bodies()[1];
  ASSERT_EQ(top.motion[1], AxisMotion::kFree) << "the gouge never carried the load";
  EXPECT_EQ(top.external_force.y(), -layer.load_force());
  EXPECT_EQ(top.motion[0], AxisMotion::kPrescribed);
  EXPECT_EQ(top.velocity.x(), 0.0);

  ShearParams shear;
  shear.velocity = 0.01;
  shear.drive_stiffness = 2000;
  layer.start_shear(shear);
  layer.advance(50);
  EXPECT_EQ(top.motion[0], AxisMotion::kFree);
  EXPECT_EQ(top.external_force.y(), -layer.load_force());
  const LayerSample now = layer.sample();
  EXPECT_GT(now.drive_displacement, 0.0);
  EXPECT_NEAR(top.external_force.x(), 2000 * (now.drive_displacement - now.shear_displacement),
              1e-9 * 2000 * now.drive_displacement);
}

TEST(LayerPack, SameSeedSamePacking) {
  const ShearedLayer a = ShearedLayer::pack(tiny(), 1);
  const ShearedLayer b = ShearedLayer::pack(tiny(), 2);
  EXPECT_EQ(a.world().particles().position, b.world().particles().position);
  EXPECT_EQ(a.world().particles().radius, b.world().particles().radius);
}

TEST(LayerPack, BadSpecNamesTheField) {
  LayerSpec s = tiny();
  s.grain_count = 0;
  EXPECT_NE(error_of(s).find("layer.grain_count"), std::string::npos);
  s = tiny();
  s.depth_z = 100e-6;
  EXPECT_NE(error_of(s).find("layer.depth_z"), std::string::npos);
  s = tiny();
  s.restitution = 0;
  EXPECT_NE(error_of(s).find("layer.restitution"), std::string::npos);
  s = tiny();
  s.loose_solid_fraction = 0.5;
  EXPECT_NE(error_of(s).find("layer.loose_solid_fraction"), std::string::npos);
}

TEST(LayerStages, RefuseToRunOutOfOrder) {
  ShearedLayer layer = ShearedLayer::pack(tiny(), 1);
  EXPECT_THROW(layer.start_shear(ShearParams{}), std::logic_error);
  EXPECT_THROW(layer.advance(1), std::logic_error);
  LayerLoad bad;
  bad.normal_stress = -1;
  EXPECT_THROW(layer.consolidate(bad, ConsolidationParams{}), std::invalid_argument);
}

TEST(LayerStages, StepsForRoundsToTheTimestep) {
  const ShearedLayer layer = ShearedLayer::pack(tiny(), 1);
  EXPECT_EQ(layer.steps_for(1.5e-6), 100u);
  EXPECT_EQ(layer.steps_for(1e-12), 1u);
  EXPECT_EQ(layer.steps_for(0), 0u);
}

}  // namespace
}  // namespace gsx::dem

// A sheared layer under the servo-controlled top plate: the normal stress it holds on average
// and the friction coefficient it settles at (DESIGN.md, The physical model).
//
// CI-sized layers: a few hundred grains of the paper's 90-150 um between corrugated plates,
// with Y = 20 GPa and dt = 27 ns (0.29 of the Rayleigh time, as the paper's 15 ns is at 65 GPa)
// so the shear covers enough strain in seconds. Shear at 0.05 m/s keeps I below 1e-3.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "gsx/dem/layer.hpp"
#include "gsx/dem/world.hpp"

namespace gsx::dem {
namespace {

LayerSpec ci_layer(std::size_t grains, double length_x) {
  LayerSpec spec;
  spec.grain_count = grains;
  spec.length_x = length_x;
  spec.thickness_y = 1.0e-3;
  spec.depth_z = 0.6e-3;
  spec.grain.youngs_modulus = 20e9;
  spec.timestep = 27e-9;
  spec.seed = 5;
  return spec;
}

struct ShearRecord {
  std::vector<LayerSample> rows;
  double mean(double LayerSample::*field, double from_displacement) const {
    double sum = 0;
    int n = 0;
    for (const LayerSample& s : rows) {
      if (s.shear_displacement < from_displacement) continue;
      sum += s.*field;
      ++n;
    }
    return n > 0 ? sum / n : 0;
  }
};

ShearRecord shear(ShearedLayer& layer, double velocity, double displacement) {
  ShearParams params;
  params.velocity = velocity;
  params.sample_interval = 100 * layer.spec().timestep;
  layer.start_shear(params);
  ShearRecord record;
  LayerCallbacks callbacks;
  callbacks.on_sample = [&](const LayerSample& s) { record.rows.push_back(s); };
  layer.advance(layer.steps_for(displacement / velocity), callbacks);
  return record;
}

TEST(LayerShear, ConstantForceLoadIsHeldOnAverage) {
  ShearedLayer layer = ShearedLayer::pack(ci_layer(200, 1.2e-3), 1);
  const LayerLoad load{LoadingProtocol::kConstantForce, 0, 0.3};
  const ConsolidationResult c = layer.consolidate(load, ConsolidationParams{});
  ASSERT_TRUE(c.reached);
  EXPECT_NEAR(c.final_state.normal_force, 0.3, 0.01 * 0.3);
  const ShearRecord r = shear(layer, 0.05, 20e-6);
  ASSERT_GT(r.rows.size(), 100u);
  EXPECT_NEAR(r.mean(&LayerSample::normal_force, 0), 0.3, 0.02 * 0.3);
}

// Consolidating without friction lets the grains slide into a denser pack (towards the random
// close packing); the pair's friction is back for the shear, and no contact keeps history.
TEST(LayerShear, FrictionlessConsolidationPacksDenserAndRestoresTheFriction) {
  const LayerLoad load;  // constant_pressure, 500 kPa
  ShearedLayer frictional = ShearedLayer::pack(ci_layer(200, 1.2e-3), 1);
  const ConsolidationResult with_friction = frictional.consolidate(load, ConsolidationParams{});
  ShearedLayer frictionless = ShearedLayer::pack(ci_layer(200, 1.2e-3), 1);
  ConsolidationParams params;
  params.friction = 0.0;
  const ConsolidationResult without = frictionless.consolidate(load, params);
  ASSERT_TRUE(with_friction.reached);
  ASSERT_TRUE(without.reached);
  EXPECT_LT(without.final_state.porosity, with_friction.final_state.porosity - 0.01);
  EXPECT_GT(without.final_state.coordination, with_friction.final_state.coordination + 0.5);
  const World& world = frictionless.world();
  EXPECT_EQ(world.materials().pair(0, 0).friction, 0.5);
  EXPECT_EQ(world.pair_params(0, 0).friction, 0.5);
  for (const ContactHistoryEntry& e : world.contact_history()) {
    ASSERT_EQ(e.xi, Vec3::Zero()) << e.i << "-" << e.j;
  }
  // The shear then meets the grains' friction.
  const ShearRecord r = shear(frictionless, 0.05, 20e-6);
  EXPECT_GT(r.rows.back().mu, 0.05);
}

// mu is the paper's tau / sigma with sigma the applied stress; the measured force ratio is kept
// beside it; porosity counts the volume between the plates' contact surfaces, one mean plate-grain
// radius inside their grain-centre planes.
TEST(LayerShear, MuIsShearStressOverTheAppliedStressAndPorosityExcludesThePlates) {
  ShearedLayer layer = ShearedLayer::pack(ci_layer(200, 1.2e-3), 1);
  const LayerLoad load;  // constant_pressure, 500 kPa
  layer.consolidate(load, ConsolidationParams{});
  const ShearRecord r = shear(layer, 0.05, 20e-6);
  const LayerSpec& spec = layer.spec();
  const double area = spec.length_x * spec.depth_z;
  const Particles& p = layer.world().particles();
  double radius[2] = {0, 0}, count[2] = {0, 0};
  for (std::size_t i = spec.grain_count; i < p.size(); ++i) {
    radius[p.body[i]] += p.radius[i];
    count[p.body[i]] += 1;
  }
  const double plate_radii = radius[0] / count[0] + radius[1] / count[1];
  double gouge_volume = 0;
  for (std::size_t i = 0; i < spec.grain_count; ++i) {
    gouge_volume += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
  }
  bool ratio_differs = false;
  for (const LayerSample& row : r.rows) {
    EXPECT_DOUBLE_EQ(row.mu, row.shear_stress / load.normal_stress);
    EXPECT_DOUBLE_EQ(row.force_ratio, row.shear_force / row.normal_force);
    EXPECT_NEAR(row.porosity, 1 - gouge_volume / (area * (row.thickness - plate_radii)), 1e-12);
    ratio_differs = ratio_differs || std::abs(row.mu - row.force_ratio) > 1e-3;
  }
  EXPECT_TRUE(ratio_differs);  // the plate's normal force is not the load at every sample
}

TEST(LayerShearSlow, HoldsTheNormalStressAndMuSettlesInAPlausibleRange) {
  ShearedLayer layer = ShearedLayer::pack(ci_layer(500, 1.6e-3), 1);
  const LayerLoad load;  // constant_pressure, 500 kPa
  const ConsolidationResult c = layer.consolidate(load, ConsolidationParams{});
  ASSERT_TRUE(c.reached);
  // A loose frictional packing between rough plates: porosity and coordination of random
  // loose packings (solid fraction ~0.5-0.6, z ~ 3.5-4.5 without rattler removal).
  EXPECT_GT(c.final_state.porosity, 0.35);
  EXPECT_LT(c.final_state.porosity, 0.55);
  EXPECT_GT(c.final_state.coordination, 3.0);
  const ShearRecord r = shear(layer, 0.05, 0.25e-3);
  // After 0.1 mm (~10% strain) the layer is in steady shear.
  const double sigma = r.mean(&LayerSample::normal_stress, 0.1e-3);
  EXPECT_NEAR(sigma, 500e3, 0.02 * 500e3);
  const double mu = r.mean(&LayerSample::mu, 0.1e-3);
  EXPECT_GT(mu, 0.2);
  EXPECT_LT(mu, 0.6);
  for (const LayerSample& s : r.rows) ASSERT_LT(s.inertial_number, 1e-3);
  EXPECT_LT(layer.max_inertial_number(), 1e-3);
}

}  // namespace
}  // namespace gsx::dem

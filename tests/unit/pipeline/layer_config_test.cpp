// The layer's configuration mapping (layer/layer_config.hpp): each part reads only the paths it
// declares, so a stage given exactly those (its parameters) maps to the same engine parameters as
// the whole configuration, and the plan gives each stage kind exactly those.
#include "layer/layer_config.hpp"

#include <gtest/gtest.h>

#include "dag/plan.hpp"
#include "experiment/experiment.hpp"
#include "layer/configuration_paths.hpp"
#include "test_experiments.hpp"

namespace gsx::layer {
namespace {

using nlohmann::json;

json full_configuration() {
  json d = testing::small_experiment();
  d["base"]["consolidation"] = {{"friction", 0.1}};
  d["base"]["plates"] = {{"mass", "2 mg"}};
  d["base"]["shear"]["drive_stiffness"] = "1500 N/m";
  return experiment::parse_experiment(d.dump(), "t.json").runs.at(0).config;
}

template <typename Paths>
json picked(const json& c, const Paths& paths) {
  json out = json::object();
  pick_paths(c, paths, out);
  return out;
}

TEST(LayerConfig, EachPartReadsOnlyThePathsItDeclares) {
  const json c = full_configuration();
  const LayerConfig whole = layer_config(c);
  const dem::LayerSpec spec = packing(picked(c, kPackingPaths));
  EXPECT_EQ(spec.grain_count, whole.spec.grain_count);
  EXPECT_EQ(spec.plate_mass, 2e-6);
  EXPECT_EQ(spec.timestep, whole.spec.timestep);
  EXPECT_EQ(loading(picked(c, kLoadingPaths)).normal_stress, 500e3);
  const dem::ConsolidationParams k = consolidation(picked(c, kConsolidationPaths));
  ASSERT_TRUE(k.friction.has_value());
  EXPECT_EQ(*k.friction, 0.1);
  EXPECT_EQ(k.sample_interval, 1e-6);
  const dem::ShearParams s = shear(picked(c, kShearPaths));
  EXPECT_EQ(s.drive_stiffness, 1500);
  EXPECT_EQ(s.velocity, 6e-3);
  EXPECT_EQ(s.snapshot_interval, 5e-4);
  EXPECT_EQ(whole.displacement, 3e-5);
  EXPECT_EQ(whole.segment_displacement, 1e-5);
  // A part given less than it declares fails loudly instead of reading a default.
  EXPECT_THROW(shear(picked(c, kLoadingPaths)), nlohmann::json::out_of_range);
}

TEST(LayerConfig, PickKeepsTheNestingAndSkipsAbsentPaths) {
  const json c =
      json::parse(R"({"shear": {"velocity": 1, "displacement": 2}, "outputs": {"a": 3}})");
  constexpr std::array<std::string_view, 3> paths{"shear.velocity", "outputs", "plates.mass"};
  EXPECT_EQ(picked(c, paths), json::parse(R"({"shear": {"velocity": 1}, "outputs": {"a": 3}})"));
}

TEST(LayerConfig, ThePlanGivesEachDemStageExactlyItsDeclaredPaths) {
  json d = testing::small_experiment();
  const experiment::Experiment e = experiment::parse_experiment(d.dump(), "t.json");
  const json& c = e.runs.at(0).config;
  const dag::Plan plan = dag::build_plan(e, "v1");
  for (const auto& stage : plan.stages()) {
    if (stage.kind == dag::StageKind::pack) {
      EXPECT_EQ(stage.params, picked(c, kPackingPaths));
    }
    if (stage.kind == dag::StageKind::consolidate) {
      json expected = picked(c, kLoadingPaths);
      pick_paths(c, kConsolidationPaths, expected);
      EXPECT_EQ(stage.params, expected);
    }
    if (stage.kind == dag::StageKind::shear) {
      json expected = picked(c, kShearPaths);
      expected["outputs"].erase(kOutputsNotOfTheShear);
      // Without slip snapshots the recorder's margin is not read, and not in the key.
      if (c["outputs"]["slip_snapshot_interval"] == 0) expected["outputs"].erase("slip_margin");
      expected["shear"]["segment_displacement"] = c["shear"]["segment_displacement"];
      expected["segment"] = stage.params["segment"];
      EXPECT_EQ(stage.params, expected);
    }
  }
}

}  // namespace
}  // namespace gsx::layer

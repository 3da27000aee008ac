// Sweep x series x protocols, constant_force taken from a reference variant.
#include <gtest/gtest.h>

#include "experiment/experiment.hpp"
#include "test_experiments.hpp"

namespace gsx::experiment {
namespace {

using nlohmann::json;

TEST(Expansion, SweepIsTheCartesianProduct) {
  json d = testing::small_experiment();
  d["sweep"] = {{"loading.confining_stress", {"1 MPa", "10 MPa", "100 MPa"}}, {"seed", {1, 2}}};
  const Experiment e = parse_experiment(d.dump(), "t.json");
  ASSERT_EQ(e.runs.size(), 6u);
  EXPECT_EQ(e.runs[0].label, "loading.confining_stress=1e+06 seed=1");
  EXPECT_EQ(e.runs[5].label, "loading.confining_stress=1e+08 seed=2");
  EXPECT_DOUBLE_EQ(e.runs[2].confining_stress, 1e7);
  EXPECT_EQ(e.runs[3].seed, 2);
  EXPECT_EQ(e.runs[3].origins.at("seed"), "/sweep/seed/1");
}

TEST(Expansion, ConstantForceFromTheReferenceVariant) {
  json d = testing::small_experiment();
  d["series"] = json::array({{{"label", "I"}, {"set", {{"box.lx", "2 mm"}, {"box.ly", "0.5 mm"}}}},
                             {{"label", "II"}, {"set", {{"box.lx", "1 mm"}, {"box.ly", "1 mm"}}}}});
  d["protocols"] = json::array(
      {{{"protocol", "constant_pressure"}}, {{"protocol", "constant_force"}, {"force_from", "I"}}});
  d["base"]["loading"]["confining_stress"] = "10 MPa";
  const Experiment e = parse_experiment(d.dump(), "t.json");
  ASSERT_EQ(e.runs.size(), 4u);
  EXPECT_EQ(e.runs[1].label, "sample=I protocol=constant_force");
  EXPECT_EQ(e.runs[3].label, "sample=II protocol=constant_force");
  // Sample I under 10 MPa carries sigma * lx * lz = 1e7 * 2e-3 * 0.8e-3 = 16 N; II is loaded
  // with the same force on half the area.
  ASSERT_TRUE(e.runs[3].normal_force.has_value());
  EXPECT_NEAR(*e.runs[3].normal_force, 16.0, 1e-12);
  EXPECT_NEAR(*e.runs[1].normal_force, 16.0, 1e-12);
  EXPECT_FALSE(e.runs[2].normal_force.has_value());
  EXPECT_EQ(e.runs[2].sample_label, "II");
  EXPECT_DOUBLE_EQ(e.runs[2].config["box"]["lx"].get<double>(), 1e-3);
}

TEST(Expansion, UnknownReferenceAndSweepParameterAreReported) {
  json d = testing::small_experiment();
  d["series"] = json::array({{{"label", "I"}, {"set", json::object()}}});
  d["protocols"] = json::array({{{"protocol", "constant_force"}, {"force_from", "l"}}});
  d["sweep"] = {{"loading.confining_stres", {1e6}}};
  try {
    parse_experiment(d.dump(), "t.json");
    FAIL();
  } catch (const InvalidExperiment& e) {
    const auto& items = e.diagnostics().items();
    ASSERT_EQ(items.size(), 2u);
    EXPECT_EQ(items[0].path, "/sweep/loading.confining_stres");
    EXPECT_NE(items[0].reason.find("did you mean \"loading.confining_stress\"?"),
              std::string::npos);
    EXPECT_EQ(items[1].path, "/protocols/0/force_from");
    EXPECT_NE(items[1].reason.find("did you mean \"I\"?"), std::string::npos);
  }
}

TEST(Expansion, DottedHelpersRoundTrip) {
  json c = json::object();
  set_dotted(c, "a.b.c", 3);
  EXPECT_EQ(get_dotted(c, "a.b.c"), 3);
  EXPECT_EQ(base_pointer("loading.confining_stress"), "/base/loading/confining_stress");
}

}  // namespace
}  // namespace gsx::experiment

// Validation: all problems at once, with JSON pointers; canonical form; physics checks.
#include <gtest/gtest.h>

#include "experiment/experiment.hpp"
#include "test_experiments.hpp"

namespace gsx::experiment {
namespace {

using nlohmann::json;

std::vector<std::string> problems(const json& document) {
  try {
    parse_experiment(document.dump(), "test.json");
  } catch (const InvalidExperiment& e) {
    std::vector<std::string> lines;
    for (const auto& d : e.diagnostics().items()) lines.push_back(d.path + ": " + d.reason);
    return lines;
  }
  return {};
}

TEST(Validation, SmallExperimentIsValidAndCanonical) {
  const Experiment e = parse_experiment(testing::small_experiment().dump(), "test.json");
  ASSERT_EQ(e.runs.size(), 1u);
  const json& c = e.runs[0].config;
  EXPECT_DOUBLE_EQ(c["box"]["lx"].get<double>(), 2e-3);
  EXPECT_DOUBLE_EQ(c["loading"]["confining_stress"].get<double>(), 5e5);
  // Defaults are filled in, so writing a default explicitly does not change the experiment.
  EXPECT_DOUBLE_EQ(c["material"]["youngs_modulus"].get<double>(), 65e9);
  EXPECT_EQ(c["loading"]["protocol"], "constant_pressure");
  json explicit_default = testing::small_experiment();
  explicit_default["base"]["material"] = {{"youngs_modulus", "65 GPa"}};
  EXPECT_EQ(parse_experiment(explicit_default.dump(), "x.json").hash, e.hash);
}

TEST(Validation, ReportsEveryProblemAtOnce) {
  json d = testing::small_experiment();
  d["base"]["particles"]["cout"] = 3;
  d["base"]["loading"]["confining_stress"] = "-1 MPa";
  d["base"]["timestep"] = "fast";
  d["base"]["box"].erase("lz");
  const auto p = problems(d);
  ASSERT_EQ(p.size(), 4u) << ::testing::PrintToString(p);
  EXPECT_EQ(p[0], "/base/box: missing required key \"lz\"");
  EXPECT_EQ(p[1], "/base/loading/confining_stress: must be > 0 Pa (got -1e+06 Pa)");
  EXPECT_EQ(p[2], "/base/particles/cout: unknown key; did you mean \"count\"?");
  EXPECT_NE(p[3].find("/base/timestep: \"fast\" is not a number with a unit"), std::string::npos);
}

TEST(Validation, TimestepAboveTheRayleighLimitIsRejected) {
  json d = testing::small_experiment();
  d["base"]["timestep"] = "20 ns";
  const auto p = problems(d);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("/base/timestep: 2e-08 s exceeds 0.35 of the Rayleigh time"),
            std::string::npos)
      << p[0];
}

TEST(Validation, OverfullBoxIsRejected) {
  json d = testing::small_experiment();
  d["base"]["particles"]["count"] = 5000;
  const auto p = problems(d);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("/base/particles/count: 5000 grains fill"), std::string::npos) << p[0];
}

TEST(Validation, FastShearWarnsAboutTheQuasiStaticRegime) {
  json d = testing::small_experiment();
  d["base"]["shear"]["velocity"] = "1 m/s";
  d["base"]["outputs"]["snapshot_interval"] = "5 us";
  const Experiment e = parse_experiment(d.dump(), "test.json");
  ASSERT_EQ(e.warnings.size(), 1u);
  EXPECT_EQ(e.warnings[0].path, "/base/shear/velocity");
  EXPECT_NE(e.warnings[0].reason.find("quasi-static"), std::string::npos);
}

TEST(Validation, SweptValueIsReportedWhereItIsWritten) {
  json d = testing::small_experiment();
  d["sweep"] = {{"timestep", {"10 ns", "30 ns"}}};
  const auto p = problems(d);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].rfind("/sweep/timestep/1: 3e-08 s exceeds", 0), 0u) << p[0];
}

// A megabyte where a protocol name goes is quoted by its start and end, not whole.
TEST(Validation, AHugeValueIsQuotedCut) {
  const std::string huge(1 << 20, 'a');
  try {
    parse_experiment(R"({"name": "x", "base": {"loading": {"protocol": ")" + huge + R"("}}})",
                     "huge.json");
    FAIL();
  } catch (const InvalidExperiment& e) {
    const std::string message = e.what();
    EXPECT_LT(message.size(), 2000u) << message.size();
    EXPECT_NE(message.find("characters left out"), std::string::npos);
    EXPECT_NE(message.find("/base/loading/protocol"), std::string::npos);
  }
}

TEST(Validation, NotJsonIsOneProblemWhereTheSyntaxBreaks) {
  try {
    parse_experiment("{\"name\": ", "broken.json");
    FAIL();
  } catch (const InvalidExperiment& e) {
    ASSERT_EQ(e.diagnostics().items().size(), 1u);
    EXPECT_EQ(e.diagnostics().items()[0].path, "/name");
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
  }
}

}  // namespace
}  // namespace gsx::experiment

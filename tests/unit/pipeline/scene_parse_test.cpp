// The explicit scene format: what it accepts, and that every problem is reported at once with its
// JSON pointer.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "scene/scene.hpp"

namespace gsx::scene {
namespace {

nlohmann::json issue_example() {
  return nlohmann::json::parse(R"({
    "materials": {"glass": {"youngs_modulus": 65e9, "poisson_ratio": 0.25, "density": 2900}},
    "pairs": [{"materials": ["glass", "glass"], "restitution": 0.87, "friction": 0.5}],
    "particles": [{"material": "glass", "radius": 6e-5, "position": [0, 0, 0],
                   "velocity": [0.1, 0, 0], "angular_velocity": [0, 0, 0]}],
    "walls": [{"material": "glass", "point": [0, -1e-4, 0], "normal": [0, 1, 0]}],
    "box": {"lo": [-1e-3, -1e-3, -1e-3], "hi": [1e-3, 1e-3, 1e-3], "periodic": [false, false, false]},
    "gravity": [0, 0, 0],
    "timestep": 1e-9,
    "duration": 2e-5,
    "output": {"every": 1e-8}
  })");
}

std::vector<std::string> paths(const Diagnostics& d) {
  std::vector<std::string> out;
  for (const auto& item : d.items()) out.push_back(item.path);
  return out;
}

bool has(const Diagnostics& d, const std::string& path, const std::string& words = "") {
  for (const auto& item : d.items()) {
    if (item.path == path && item.reason.find(words) != std::string::npos) return true;
  }
  return false;
}

TEST(SceneParse, TheIssueExampleParses) {
  Diagnostics d;
  const Scene s = parse_scene(issue_example(), d);
  EXPECT_TRUE(d.empty()) << d.format("scene");
  ASSERT_EQ(s.particles.size(), 1u);
  EXPECT_EQ(s.particles[0].velocity.x(), 0.1);
  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_TRUE(s.walls[0].frictional);
  EXPECT_EQ(s.steps(), 20000u);
  EXPECT_EQ(s.output_interval(), 10u);
  ASSERT_TRUE(s.box.has_value());
  EXPECT_TRUE(s.materials.has_pair(0, 0));
}

TEST(SceneParse, UnitsAreConvertedToSI) {
  auto j = issue_example();
  j["particles"][0]["radius"] = "60 um";
  j["timestep"] = "1 ns";
  j["materials"]["glass"]["youngs_modulus"] = "65 GPa";
  Diagnostics d;
  const Scene s = parse_scene(j, d);
  ASSERT_TRUE(d.empty()) << d.format("scene");
  EXPECT_DOUBLE_EQ(s.particles[0].radius, 60e-6);
  EXPECT_DOUBLE_EQ(s.timestep, 1e-9);
  EXPECT_DOUBLE_EQ(s.materials.material(0).youngs_modulus, 65e9);
}

TEST(SceneParse, EveryProblemIsReportedWithItsPath) {
  auto j = issue_example();
  j["partikles"] = nlohmann::json::array();
  j["particles"][0]["material"] = "glas";
  j["particles"][0]["radius"] = -1;
  j["particles"][0]["colour"] = "red";
  j["walls"][0]["normal"] = {0, 0, 0};
  j["box"]["hi"][1] = -2e-3;
  j["timestep"] = "1 parsec";
  j["output"]["every"] = 0;
  Diagnostics d;
  parse_scene(j, d);
  EXPECT_TRUE(has(d, "/partikles", "did you mean \"particles\"")) << d.format("scene");
  EXPECT_TRUE(has(d, "/particles/0/material", "did you mean \"glass\""));
  EXPECT_TRUE(has(d, "/particles/0/radius", "> 0"));
  EXPECT_TRUE(has(d, "/particles/0/colour", "unknown key"));
  EXPECT_TRUE(has(d, "/walls/0/normal", "zero"));
  EXPECT_TRUE(has(d, "/box/hi/1", "exceed"));
  EXPECT_TRUE(has(d, "/timestep", "unit"));
  EXPECT_TRUE(has(d, "/output/every", "> 0"));
  EXPECT_GE(d.items().size(), 8u);
}

TEST(SceneParse, MissingMixedPairIsAnError) {
  auto j = issue_example();
  j["materials"]["steel"] = {{"youngs_modulus", 200e9}, {"poisson_ratio", 0.3}, {"density", 7800}};
  j["walls"][0]["material"] = "steel";
  Diagnostics d;
  parse_scene(j, d);
  EXPECT_TRUE(has(d, "/pairs", "\"glass\" and \"steel\"")) << d.format("scene");
}

TEST(SceneParse, UnsafeTimestepNamesTheLimit) {
  auto j = issue_example();
  j["timestep"] = 1e-7;
  Diagnostics d;
  parse_scene(j, d);
  EXPECT_TRUE(has(d, "/timestep", "reduce the timestep to at most")) << d.format("scene");
}

TEST(SceneParse, RequiredKeysAndTypes) {
  Diagnostics d;
  parse_scene(nlohmann::json::parse(R"({"particles": 3, "gravity": [0, 0]})"), d);
  const auto p = paths(d);
  for (const char* required : {"/materials", "/pairs", "/timestep", "/duration"}) {
    EXPECT_TRUE(has(d, required, "required")) << required << "\n" << d.format("scene");
  }
  EXPECT_TRUE(has(d, "/particles", "array"));
  EXPECT_TRUE(has(d, "/gravity", "3 numbers"));
}

TEST(SceneParse, PeriodicAxisMustHoldTwoInteractionRanges) {
  auto j = issue_example();
  j["box"] = {{"lo", {0, 0, 0}}, {"hi", {2e-4, 1e-3, 1e-3}}, {"periodic", {true, false, false}}};
  Diagnostics d;
  parse_scene(j, d);
  EXPECT_TRUE(has(d, "/box/periodic/0", "periodic axis")) << d.format("scene");
}

}  // namespace
}  // namespace gsx::scene

// The "layer" section of `gsx simulate` scenes: every problem reported with its JSON pointer,
// and a stopped run resumed from its checkpoint ending with the files of a run never stopped.
#include "scene/layer_scene.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scene/layer_scene_output.hpp"
#include "scene/layer_scene_run.hpp"
#include "util/atomic_file.hpp"

namespace gsx::scene {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json tiny_scene() {
  return json::parse(R"({
    "materials": {"glass": {"youngs_modulus": "20 GPa", "poisson_ratio": 0.25, "density": 2900}},
    "pairs": [{"materials": ["glass", "glass"], "restitution": 0.87, "friction": 0.5}],
    "timestep": "27 ns",
    "layer": {
      "material": "glass",
      "grains": {"count": 100, "seed": 2},
      "size": {"lx": "1 mm", "ly": "0.5 mm", "lz": "0.5 mm"},
      "loading": {"protocol": "constant_pressure", "confining_stress": "500 kPa"},
      "consolidation": {"max_duration": "0.4 ms"},
      "shear": {"velocity": "50 mm/s", "drive_stiffness": "2000 N/m", "duration": "0.1 ms"},
      "output": {"timeseries_every": "2.7 us", "snapshots_every": "27 us",
                 "checkpoints_every": "27 us"}
    }
  })");
}

class LayerSceneFiles : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("gsx_layer_scene_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  fs::path write(const json& scene, const std::string& name = "scene.json") {
    util::write_file_atomically(dir / name, scene.dump());
    return dir / name;
  }
  std::string problems(const json& scene) {
    try {
      load_scene_file(write(scene));
    } catch (const InvalidScene& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(LayerSceneFiles, ParsesUnitsIntoTheEngineParameters) {
  const LoadedScene s = load_scene_file(write(tiny_scene()));
  ASSERT_TRUE(s.layer.has_value());
  EXPECT_EQ(s.layer->spec.grain_count, 100u);
  EXPECT_DOUBLE_EQ(s.layer->spec.length_x, 1e-3);
  EXPECT_DOUBLE_EQ(s.layer->spec.timestep, 27e-9);
  EXPECT_DOUBLE_EQ(s.layer->spec.grain.youngs_modulus, 20e9);
  EXPECT_DOUBLE_EQ(s.layer->spec.friction, 0.5);
  EXPECT_DOUBLE_EQ(s.layer->load.normal_stress, 500e3);
  EXPECT_DOUBLE_EQ(s.layer->shear.drive_stiffness, 2000);
  EXPECT_DOUBLE_EQ(s.layer->shear_duration, 1e-4);
  EXPECT_FALSE(s.layer->consolidation.friction.has_value());  // the pair's friction throughout
  json frictionless = tiny_scene();
  frictionless["layer"]["consolidation"]["friction"] = 0;
  const LoadedScene f = load_scene_file(write(frictionless));
  ASSERT_TRUE(f.layer->consolidation.friction.has_value());
  EXPECT_EQ(*f.layer->consolidation.friction, 0.0);
}

TEST_F(LayerSceneFiles, ReportsEveryProblemWithItsPath) {
  json bad = tiny_scene();
  bad["layer"]["grains"]["colour"] = "red";
  bad["layer"]["loading"] = {{"protocol", "constant_volume"}};
  bad["layer"]["shear"].erase("duration");
  bad["duration"] = "1 ms";
  bad["layer"]["consolidation"]["friction"] = -0.1;
  const std::string text = problems(bad);
  EXPECT_NE(text.find("/layer/consolidation/friction: must be >= 0"), std::string::npos) << text;
  EXPECT_NE(text.find("/layer/grains/colour: unknown key"), std::string::npos) << text;
  EXPECT_NE(text.find("/layer/loading/protocol"), std::string::npos) << text;
  EXPECT_NE(text.find("/layer/shear/duration"), std::string::npos) << text;
  json no_pair = tiny_scene();
  no_pair["materials"]["steel"] = no_pair["materials"]["glass"];
  no_pair["layer"]["material"] = "steel";
  EXPECT_NE(problems(no_pair).find("/pairs"), std::string::npos);
  json explicit_keys = tiny_scene();
  explicit_keys["duration"] = "1 ms";
  EXPECT_NE(problems(explicit_keys).find("/duration"), std::string::npos);
}

TEST_F(LayerSceneFiles, ResumedRunEndsWithTheFilesOfARunNeverStopped) {
  const LoadedScene scene = load_scene_file(write(tiny_scene()));
  LayerRunOptions options;
  options.threads = 1;
  run_layer_scene(scene, dir / "straight", options);

  // The same run with its newest checkpoint gone (as if it died before writing it): resuming
  // starts from the one before, cuts the time series and snapshots back to it, runs the rest.
  run_layer_scene(scene, dir / "stopped", options);
  const auto checkpoints = checkpoints_newest_first(dir / "stopped" / "checkpoints");
  ASSERT_EQ(checkpoints.size(), 2u);
  fs::remove(checkpoints[0]);  // as if the run died before writing its last checkpoint
  EXPECT_THROW(run_layer_scene(scene, dir / "stopped", options), LayerRunRefused);
  options.resume = true;
  options.threads = 2;
  const LayerRunSummary resumed = run_layer_scene(scene, dir / "stopped", options);
  EXPECT_TRUE(resumed.resumed);
  EXPECT_GT(resumed.shear_steps, 0u);
  for (const char* file : {"timeseries.csv", "scene.json"}) {
    EXPECT_EQ(util::read_text_file(dir / "straight" / file),
              util::read_text_file(dir / "stopped" / file))
        << file;
  }
  std::size_t snapshots = 0;
  for (const auto& entry : fs::directory_iterator(dir / "straight" / "snapshots")) {
    ++snapshots;
    EXPECT_EQ(util::read_text_file(entry.path()),
              util::read_text_file(dir / "stopped" / "snapshots" / entry.path().filename()));
  }
  EXPECT_EQ(snapshots, 2u * 3u);  // particles and contacts at 27, 54 and 81 us of shear

  json other = tiny_scene();
  other["layer"]["grains"]["seed"] = 3;
  EXPECT_THROW(
      run_layer_scene(load_scene_file(write(other, "other.json")), dir / "stopped", options),
      LayerRunRefused);
}

}  // namespace
}  // namespace gsx::scene

// `gsx simulate` layer scenes (layer/layer_scene.hpp, layer/layer_simulation.hpp): a layer is an
// experiment's run configuration (its keys, units, defaults and checks), every problem reported
// under /layer, keys of the earlier format with their new spelling; a run stopped in its shear
// and resumed ends with the files of a run never stopped.
#include "layer/layer_scene.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <thread>

#include "layer/layer_simulation.hpp"
#include "layer/shear_run.hpp"
#include "scene/scene.hpp"
#include "util/atomic_file.hpp"
#include "util/tsv.hpp"

namespace gsx::layer {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json tiny_scene() {
  return json::parse(R"({
    "description": "100 grains, sheared 60 um",
    "layer": {
      "seed": 2,
      "material": {"youngs_modulus": "20 GPa"},
      "particles": {"count": 100},
      "box": {"lx": "1 mm", "ly": "0.5 mm", "lz": "0.5 mm"},
      "loading": {"protocol": "constant_pressure", "confining_stress": "500 kPa"},
      "consolidation": {"max_duration": "0.4 ms"},
      "shear": {"velocity": "50 mm/s", "drive_stiffness": "2000 N/m", "displacement": "60 um",
                "segment_displacement": "20 um"},
      "timestep": "27 ns",
      "outputs": {"sample_interval": "2.7 us", "snapshot_interval": "0.1 ms"}
    }
  })");
}

std::string problems(const json& scene) {
  try {
    parse_layer_scene(scene, "scene.json");
  } catch (const experiment::InvalidExperiment& e) {
    return e.what();
  }
  return "";
}

TEST(LayerScene, ReadsTheExperimentsKeysIntoTheEngineParameters) {
  const LayerScene s = parse_layer_scene(tiny_scene(), "scene.json");
  EXPECT_EQ(s.config.spec.grain_count, 100u);
  EXPECT_EQ(s.config.spec.seed, 2u);
  EXPECT_DOUBLE_EQ(s.config.spec.length_x, 1e-3);
  EXPECT_DOUBLE_EQ(s.config.spec.timestep, 27e-9);
  EXPECT_DOUBLE_EQ(s.config.spec.grain.youngs_modulus, 20e9);
  EXPECT_DOUBLE_EQ(s.config.spec.friction, 0.5);  // the schema's default
  EXPECT_DOUBLE_EQ(s.config.load.normal_stress, 500e3);
  EXPECT_DOUBLE_EQ(s.config.shear.drive_stiffness, 2000);
  EXPECT_DOUBLE_EQ(s.config.displacement, 6e-5);
  EXPECT_DOUBLE_EQ(s.config.consolidation.sample_interval, 2.7e-6);
  EXPECT_FALSE(s.config.consolidation.friction.has_value());
}

TEST(LayerScene, ReportsEveryProblemUnderLayer) {
  json bad = tiny_scene();
  bad["layer"]["particles"]["colour"] = "red";
  bad["layer"]["loading"]["protocol"] = "constant_volume";
  bad["layer"]["consolidation"]["friction"] = -0.1;
  const std::string text = problems(bad);
  for (const char* path :
       {"/layer/particles/colour", "/layer/loading/protocol", "/layer/consolidation/friction"}) {
    EXPECT_NE(text.find(std::string("scene.json: ") + path + ":"), std::string::npos)
        << path << "\n"
        << text;
  }
  EXPECT_EQ(text.find("/base"), std::string::npos) << text;
  // The experiments' physics checks, once the schema is satisfied.
  json fast = tiny_scene();
  fast["layer"]["timestep"] = "1 us";  // far above the Rayleigh limit
  EXPECT_NE(problems(fast).find("scene.json: /layer/timestep: "), std::string::npos)
      << problems(fast);
}

TEST(LayerScene, KeysOfTheEarlierFormatNameTheirNewSpelling) {
  json old = tiny_scene();
  old["timestep"] = "27 ns";
  old["skin"] = "20 um";
  old["layer"]["grains"] = {{"count", 100}, {"seed", 2}};
  old["layer"]["size"] = old["layer"]["box"];
  old["layer"]["output"] = {{"timeseries_every", "5 us"}};
  old["layer"]["shear"]["duration"] = "1 ms";
  old["layer"]["material"] = "glass";
  const std::string text = problems(old);
  for (const char* expected :
       {"/timestep: moved to /layer/timestep", "/skin: moved to /layer/neighbour_skin",
        "/layer/grains: renamed /layer/particles", "/layer/size: renamed /layer/box",
        "/layer/output: renamed /layer/outputs: timeseries_every is sample_interval",
        "/layer/shear/duration: replaced by /layer/shear/displacement",
        "/layer/material: is the material itself now"}) {
    EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
  }
}

TEST(ShippedScenes, AllValidate) {
  for (const auto& entry : fs::directory_iterator(fs::path(GSX_EXPERIMENTS_DIR) / "scenes")) {
    const json document = json::parse(util::read_text_file(entry.path()));
    if (is_layer_scene(document)) {
      EXPECT_NO_THROW(parse_layer_scene(document, entry.path().string())) << entry.path();
    } else {
      EXPECT_NO_THROW(scene::load_scene(entry.path())) << entry.path();
    }
  }
}

class LayerSimulation : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("gsx_layer_sim_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

std::vector<fs::path> files_below(const fs::path& root) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), root));
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST_F(LayerSimulation, AStoppedShearResumesToTheFilesOfARunNeverStopped) {
  const LayerScene scene = parse_layer_scene(tiny_scene(), "scene.json");
  LayerSimulationOptions options;
  options.threads = 1;
  const LayerSimulationSummary straight = simulate_layer(scene, dir / "straight", options);
  EXPECT_EQ(straight.shear_steps, 44444u);  // 60 um at 50 mm/s, 27 ns steps
  // The snapshots for ParaView: three parts each in snapshots.pvd (docs/formats.md).
  const std::string pvd = util::read_text_file(dir / "straight" / "snapshots.pvd");
  std::size_t datasets = 0;
  for (auto at = pvd.find("<DataSet "); at != std::string::npos;
       at = pvd.find("<DataSet ", at + 1)) {
    ++datasets;
  }
  const json summary = json::parse(util::read_text_file(dir / "straight" / "summary.json"));
  EXPECT_GT(summary["snapshots"].get<std::size_t>(), 0u);
  EXPECT_EQ(datasets, 3 * summary["snapshots"].get<std::size_t>());
  EXPECT_TRUE(fs::exists(dir / "straight" / "vtk" / "contacts_000000.vtp"));

  // Stopped as soon as its shear has begun: the driver saves a resume point after its first
  // chunk of steps and throws.
  std::atomic<bool> stop{false};
  options.stop = &stop;
  std::thread stopper([&] {
    while (!fs::exists(dir / "stopped" / "time_series.tsv")) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    stop = true;
  });
  EXPECT_THROW(simulate_layer(scene, dir / "stopped", options), ShearRunStopped);
  stopper.join();
  stop = false;
  EXPECT_THROW(simulate_layer(scene, dir / "stopped", options), LayerRunRefused);  // no --resume
  options.resume = true;
  // A recorded scene.json that is no longer JSON is named, not a bare parse error.
  const fs::path recorded_scene = dir / "stopped" / "scene.json";
  const std::string scene_bytes = util::read_text_file(recorded_scene);
  util::write_file_atomically(recorded_scene, scene_bytes.substr(0, scene_bytes.size() / 2));
  try {
    simulate_layer(scene, dir / "stopped", options);
    ADD_FAILURE() << "a damaged scene.json was resumed";
  } catch (const LayerRunRefused& e) {
    EXPECT_NE(std::string(e.what()).find(recorded_scene.string() + " is damaged"),
              std::string::npos)
        << e.what();
  }
  util::write_file_atomically(recorded_scene, scene_bytes);
  options.threads = 2;
  const LayerSimulationSummary resumed = simulate_layer(scene, dir / "stopped", options);
  EXPECT_FALSE(resumed.consolidated_now);
  EXPECT_TRUE(resumed.resumed);
  EXPECT_GT(resumed.resumed_at, 0u);
  EXPECT_LT(resumed.resumed_at, resumed.shear_steps);
  EXPECT_EQ(util::read_tsv(dir / "stopped" / "time_series.tsv").rows.size(),
            444u);  // one per 100 steps
  EXPECT_EQ(files_below(dir / "straight"), files_below(dir / "stopped"));
  for (const fs::path& file : files_below(dir / "straight")) {
    if (file.extension() == ".ckpt") continue;  // the engine's own bit-identity tests cover these
    EXPECT_EQ(util::read_text_file(dir / "straight" / file),
              util::read_text_file(dir / "stopped" / file))
        << file;
  }
  EXPECT_TRUE(simulate_layer(scene, dir / "stopped", options).already_complete);

  json other = tiny_scene();
  other["layer"]["seed"] = 3;
  EXPECT_THROW(simulate_layer(parse_layer_scene(other, "other.json"), dir / "stopped", options),
               LayerRunRefused);
}

}  // namespace
}  // namespace gsx::layer

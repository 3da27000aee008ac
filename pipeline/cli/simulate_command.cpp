// `gsx simulate SCENE.json --out DIR`: one DEM run of an explicit scene (docs/simulate.md).
#include <fmt/format.h>

#include <filesystem>

#include "cli/commands.hpp"
#include "scene/layer_scene.hpp"
#include "scene/layer_scene_run.hpp"
#include "scene/scene.hpp"
#include "scene/scene_run.hpp"

namespace gsx::cli {
namespace {

// A scene with a "layer" section (docs/layer.md): timeseries.csv, snapshots, checkpoints.
void run_layer_scene_command(const scene::LoadedScene& loaded, const std::string& scene_file,
                             const std::string& out_dir, int threads, bool resume) {
  scene::LayerRunOptions options;
  options.threads = threads;
  options.resume = resume;
  options.log = [](const std::string& line) { fmt::print(stderr, "{}\n", line); };
  scene::LayerRunSummary s;
  try {
    s = scene::run_layer_scene(loaded, out_dir, options);
  } catch (const scene::LayerRunRefused& e) {
    throw UserError(e.what(), kUsage);
  } catch (const dem::ConfigError& e) {
    throw UserError(scene_file + ": " + e.what(), kBadInput);
  } catch (const std::invalid_argument& e) {
    throw UserError(scene_file + ": " + e.what(), kBadInput);
  }
  fmt::print(
      "{}: {} shear steps, mu = {:.4f}, sigma_n = {:.6g} Pa, h = {:.6g} m, max I = {:.3g}, "
      "{:.1f} ns per particle-step; wrote {}/timeseries.csv\n",
      scene_file, s.shear_steps, s.final_state.mu, s.final_state.normal_stress,
      s.final_state.thickness, s.max_inertial_number, s.ns_per_particle_step, out_dir);
}

}  // namespace

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand(
      "simulate", "Run one DEM scene (materials, particles, walls, box) and write CSV output");
  auto scene_file = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  auto threads = std::make_shared<int>(0);
  auto resume = std::make_shared<bool>(false);
  command->add_option("scene", *scene_file, "Scene JSON file")->required();
  command->add_option("--out", *out_dir, "Output directory (created if missing)")->required();
  command->add_option("--threads", *threads, "OpenMP threads (default: OMP_NUM_THREADS)")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--resume", *resume,
                    "Layer scenes: continue the stopped run in --out from its newest checkpoint");
  command->callback([scene_file, out_dir, threads, resume, &exit_code] {
    scene::LoadedScene loaded;
    try {
      loaded = scene::load_scene_file(*scene_file);
    } catch (const scene::InvalidScene& e) {
      throw UserError(e.what(), kBadInput);
    }
    if (loaded.layer) {
      run_layer_scene_command(loaded, *scene_file, *out_dir, *threads, *resume);
      exit_code = kOk;
      return;
    }
    if (*resume) throw UserError("--resume applies to layer scenes only", kUsage);
    const scene::Scene& scene = loaded.scene;
    scene::SceneRunSummary summary;
    try {
      summary = scene::run_explicit_scene(scene, *out_dir, *threads);
    } catch (const dem::ConfigError& e) {
      throw UserError(*scene_file + ": " + e.what(), kBadInput);
    }
    fmt::print(
        "{}: {} steps on {} thread(s), {} outputs, {} neighbour builds, {:.1f} ns per "
        "particle-step; wrote {}/particles.csv and {}/contacts.csv\n",
        *scene_file, summary.steps, summary.threads, summary.outputs, summary.neighbor_builds,
        summary.ns_per_particle_step, *out_dir, *out_dir);
    exit_code = kOk;
  });
}

}  // namespace gsx::cli

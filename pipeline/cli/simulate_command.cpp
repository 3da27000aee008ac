// `gsx simulate SCENE.json --out DIR`: one DEM run of an explicit scene (docs/simulate.md).
#include <fmt/format.h>
#include <signal.h>

#include <atomic>
#include <filesystem>

#include "cli/commands.hpp"
#include "layer/layer_simulation.hpp"
#include "layer/shear_run.hpp"
#include "scene/scene.hpp"
#include "scene/scene_checks.hpp"
#include "scene/scene_run.hpp"
#include "util/atomic_file.hpp"
#include "util/json_input.hpp"

namespace gsx::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void stop_simulation_on_signal(int) {
  g_stop.store(true);
}

// A scene with a "layer" section (docs/layer.md). SIGINT/SIGTERM stop the shear at its next
// chunk of steps with a resume point saved.
void run_layer_scene_command(const nlohmann::json& document, const std::string& scene_file,
                             const std::string& out_dir, int threads, bool resume) {
  layer::LayerScene scene;
  try {
    scene = layer::parse_layer_scene(document, scene_file);
  } catch (const experiment::InvalidExperiment& e) {
    throw UserError(e.what(), kBadInput);
  }
  for (const auto& w : scene.warnings) {
    fmt::print(stderr, "{}: warning: {}: {}\n", scene_file, w.path, w.reason);
  }
  struct sigaction action {};
  action.sa_handler = stop_simulation_on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  layer::LayerSimulationOptions options;
  options.threads = threads;
  options.resume = resume;
  options.stop = &g_stop;
  layer::LayerSimulationSummary s;
  try {
    s = layer::simulate_layer(scene, out_dir, options);
  } catch (const layer::LayerRunRefused& e) {
    throw UserError(e.what(), kUsage);
  } catch (const layer::ShearRunStopped&) {
    throw UserError(fmt::format("stopped; continue with: gsx simulate {} --out {} --resume",
                                scene_file, out_dir),
                    kInterrupted);
  } catch (const dem::ConfigError& e) {
    throw UserError(scene_file + ": " + e.what(), kBadInput);
  } catch (const std::invalid_argument& e) {
    throw UserError(scene_file + ": " + e.what(), kBadInput);
  }
  if (s.already_complete) {
    fmt::print("{}: the run in {} is complete already (summary.json)\n", scene_file, out_dir);
    return;
  }
  fmt::print(
      "{}: {} shear steps, mu = {:.4f}, sigma_n = {:.6g} Pa, h = {:.6g} m, max I = {:.3g}, "
      "{:.1f} ns per particle-step; wrote {}/time_series.tsv\n",
      scene_file, s.shear_steps, s.final_state.mu, s.final_state.normal_stress,
      s.final_state.thickness, s.max_inertial_number, s.ns_per_particle_step, out_dir);
}

nlohmann::json read_scene_document(const std::string& scene_file) {
  std::string text;
  try {
    text = util::read_text_file(scene_file);
  } catch (const std::exception&) {
    throw UserError(scene_file + ": /: cannot read the file", kBadInput);
  }
  try {
    return util::parse_user_json(text);
  } catch (const util::JsonInputError& e) {
    throw UserError(scene_file + ": " + e.pointer() + ": " + e.what(), kBadInput);
  }
}

}  // namespace

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand(
      "simulate",
      "Run one DEM scene: explicit (materials, particles, walls, box) or a sheared layer");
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
    const nlohmann::json document = read_scene_document(*scene_file);
    if (layer::is_layer_scene(document)) {
      run_layer_scene_command(document, *scene_file, *out_dir, *threads, *resume);
      exit_code = kOk;
      return;
    }
    if (*resume) throw UserError("--resume applies to layer scenes only", kUsage);
    scene::Scene scene;
    try {
      scene = scene::load_scene(*scene_file);
    } catch (const scene::InvalidScene& e) {
      throw UserError(e.what(), kBadInput);
    }
    scene::SceneRunSummary summary;
    try {
      summary = scene::run_explicit_scene(scene, *scene_file, *out_dir, *threads);
    } catch (const scene::InvalidScene& e) {
      throw UserError(e.what(), kBadInput);
    } catch (const dem::ConfigError& e) {
      throw UserError(*scene_file + ": " + e.what(), kBadInput);
    } catch (const scene::SceneRunDiverged& e) {
      throw UserError(*scene_file + ": the run stopped: " + e.what() + "; nothing was written",
                      kFailure);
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

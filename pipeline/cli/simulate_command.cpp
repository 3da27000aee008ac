// `gsx simulate SCENE.json --out DIR`: one DEM run of an explicit scene (docs/simulate.md).
#include <fmt/format.h>

#include <filesystem>

#include "cli/commands.hpp"
#include "scene/scene.hpp"
#include "scene/scene_run.hpp"

namespace gsx::cli {

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand(
      "simulate", "Run one DEM scene (materials, particles, walls, box) and write CSV output");
  auto scene_file = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  auto threads = std::make_shared<int>(0);
  command->add_option("scene", *scene_file, "Scene JSON file")->required();
  command->add_option("--out", *out_dir, "Output directory (created if missing)")->required();
  command->add_option("--threads", *threads, "OpenMP threads (default: OMP_NUM_THREADS)")
      ->check(CLI::NonNegativeNumber);
  command->callback([scene_file, out_dir, threads, &exit_code] {
    scene::Scene scene;
    try {
      scene = scene::load_scene(*scene_file);
    } catch (const scene::InvalidScene& e) {
      throw UserError(e.what(), kBadInput);
    }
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

#include "scene/scene_run.hpp"

#include <chrono>

#include "scene/scene_checks.hpp"
#include "scene/scene_output.hpp"

namespace gsx::scene {
namespace {

constexpr std::uint64_t kSoundnessCheckInterval = 16;

}  // namespace

SceneRunSummary run_explicit_scene(const Scene& scene, const std::string& source,
                                   const std::filesystem::path& directory, int threads) {
  dem::World world = build_world(scene, threads);
  Diagnostics problems;
  check_start_overlaps(world, problems);
  if (!problems.empty()) throw InvalidScene(source, problems);
  check_state_sound(world);
  std::filesystem::create_directories(directory);
  SceneOutput output(directory, scene.output_vtk);
  SceneRunSummary summary;
  summary.steps = scene.steps();
  summary.threads = world.threads();
  const std::uint64_t every = scene.output_interval();
  output.write(world);
  ++summary.outputs;
  const auto start = std::chrono::steady_clock::now();
  for (std::uint64_t s = 1; s <= summary.steps; ++s) {
    world.step();
    // Every few steps (a pass over the particles, against a step's pass over their contacts),
    // and before anything is written.
    const bool output_now = (every > 0 && s % every == 0) || s == summary.steps;
    if (output_now || s % kSoundnessCheckInterval == 0) check_state_sound(world);
    if (output_now) {
      output.write(world);
      ++summary.outputs;
    }
  }
  summary.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  output.finish();
  summary.neighbor_builds = world.neighbor_builds();
  const double particle_steps =
      static_cast<double>(summary.steps) * static_cast<double>(world.particles().size());
  if (particle_steps > 0)
    summary.ns_per_particle_step = summary.wall_seconds / particle_steps * 1e9;
  return summary;
}

}  // namespace gsx::scene

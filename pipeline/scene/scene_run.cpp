#include "scene/scene_run.hpp"

#include <chrono>

#include "scene/scene_output.hpp"

namespace gsx::scene {

SceneRunSummary run_explicit_scene(const Scene& scene, const std::filesystem::path& directory,
                                   int threads) {
  dem::World world = build_world(scene, threads);
  std::filesystem::create_directories(directory);
  SceneOutput output(directory);
  SceneRunSummary summary;
  summary.steps = scene.steps();
  summary.threads = world.threads();
  const std::uint64_t every = scene.output_interval();
  output.write(world);
  ++summary.outputs;
  const auto start = std::chrono::steady_clock::now();
  for (std::uint64_t s = 1; s <= summary.steps; ++s) {
    world.step();
    if ((every > 0 && s % every == 0) || s == summary.steps) {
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

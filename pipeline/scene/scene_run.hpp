#pragma once
// Running an explicit scene: the World, its outputs at every output interval (and at the first
// and last step), written into a directory.
#include <cstdint>
#include <filesystem>
#include <string>

#include "scene/scene.hpp"

namespace gsx::scene {

struct SceneRunSummary {
  std::uint64_t steps = 0;
  std::uint64_t outputs = 0;  // states written
  std::uint64_t neighbor_builds = 0;
  int threads = 0;
  double wall_seconds = 0;
  double ns_per_particle_step = 0;
};

// Runs `scene` and writes DIR/particles.csv and DIR/contacts.csv (created as temporaries,
// renamed at the end; an interrupted run leaves no partial file under the final names).
// Throws InvalidScene (naming `source`) for starting overlaps too deep, before writing anything,
// and SceneRunDiverged when the state stops being sound (scene/scene_checks.hpp).
SceneRunSummary run_explicit_scene(const Scene& scene, const std::string& source,
                                   const std::filesystem::path& directory, int threads);

}  // namespace gsx::scene

#pragma once
// Running a layer scene into a directory (docs/layer.md): pack, consolidate, shear in segments
// with a checkpoint after each, time series and snapshots as it goes. With resume, a stopped run
// continues from its newest readable checkpoint and ends with the same files, bit for bit, as a
// run never stopped.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

#include "gsx/dem/layer.hpp"
#include "scene/layer_scene.hpp"

namespace gsx::scene {

// A directory that cannot take this run (holds another run, or a different scene to resume).
class LayerRunRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LayerRunOptions {
  int threads = 0;
  bool resume = false;
  std::function<void(const std::string&)> log;  // progress and warnings, one line each
};

struct LayerRunSummary {
  bool resumed = false;
  std::uint64_t resumed_from_step = 0;
  bool consolidation_reached = true;  // of this invocation's consolidation, if it ran one
  dem::LayerSample consolidated;      // state at the end of consolidation, if it ran
  dem::LayerSample final_state;
  std::uint64_t shear_steps = 0;  // in this invocation
  double max_inertial_number = 0;
  double wall_seconds = 0;
  double ns_per_particle_step = 0;  // of the shear in this invocation
};

LayerRunSummary run_layer_scene(const LoadedScene& scene, const std::filesystem::path& directory,
                                const LayerRunOptions& options);

}  // namespace gsx::scene

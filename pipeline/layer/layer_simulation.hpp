#pragma once
// `gsx simulate` of a layer scene into a directory (docs/layer.md): pack, consolidate, then the
// shear through the run driver (layer/shear_run.hpp) with a resume point after every
// shear.segment_displacement. DIR ends with
//   scene.json          the scene, so that --resume continues the same run
//   consolidation.tsv   the consolidation's rows, time from the start of loading
//   consolidated.ckpt   the layer after consolidation
//   time_series.tsv     the shear's rows, time from the start of shear (layer/time_series.hpp)
//   snapshots/          snapshot_<k>.tsv (layer/snapshot_file.hpp)
//   layer.ckpt          the layer at the end
//   summary.json        written last: the run is complete
// A stopped run resumed with `resume` ends with the same files, bit for bit.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <gsx/dem/layer_sample.hpp>
#include <stdexcept>

#include "layer/layer_scene.hpp"

namespace gsx::layer {

// A directory that cannot take this run (holds another run, or a different scene to resume).
class LayerRunRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LayerSimulationOptions {
  int threads = 0;
  bool resume = false;
  const std::atomic<bool>* stop = nullptr;  // set by a signal handler; polled between chunks
};

struct LayerSimulationSummary {
  bool already_complete = false;  // nothing was run: summary.json was there
  bool consolidated_now = false;  // this invocation ran the consolidation (it logs its end)
  bool resumed = false;           // the shear continued from a resume point
  std::uint64_t resumed_at = 0;   // shear steps done before this invocation
  std::uint64_t shear_steps = 0;  // of the whole shear
  dem::LayerSample final_state;
  double max_inertial_number = 0;
  double ns_per_particle_step = 0;  // of this invocation's shear steps
};

// Throws LayerRunRefused, ShearRunStopped (after saving where to resume), dem::ConfigError.
LayerSimulationSummary simulate_layer(const LayerScene& scene, const std::filesystem::path& dir,
                                      const LayerSimulationOptions& options);

}  // namespace gsx::layer

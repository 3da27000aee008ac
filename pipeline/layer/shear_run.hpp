#pragma once
// The run driver of a sheared layer's shear: checkpointed, resumable, stoppable. One driver for
// the shear stage (a segment per stage, in the stage's work/ directory) and for `gsx simulate`
// layer scenes (the whole shear in the output directory). The directory holds:
//   time_series.tsv             the shear's rows (layer/time_series.hpp), appended as it runs
//   snapshots/snapshot_<k>.tsv  (layer/snapshot_file.hpp), k counted from the first snapshot
//   resume.json, resume_<n>.ckpt  the newest resume point: the layer's checkpoint after n steps
//   resume_<n>.ckpt.queue       with the time-series bytes and snapshots that belong to it
//                               (their SHA-256), and the slip recorder's queued snapshots
//   resume.previous.json        the resume point before it, with its checkpoint and queue
// A run resumed from its resume point ends with the same files, bit for bit, as one never
// stopped, at any thread count (the engine's checkpoint-restart is bit-identical). A resume point
// whose files no longer match their checksums is not used: the run goes back to the one before
// it, else starts again, and logs a warning saying which.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <gsx/dem/layer.hpp>
#include <stdexcept>
#include <string>

#include "layer/layer_config.hpp"
#include "layer/slip_recorder.hpp"

namespace gsx::layer {

// Where a fresh run starts, asked of the caller when the directory holds no resume point.
struct ShearStart {
  dem::ShearedLayer layer;          // shearing (start_shear called)
  std::uint64_t steps = 0;          // steps to run
  std::size_t first_snapshot = 0;   // index of the run's first snapshot
  double time_origin = 0;           // s of engine time where the time series' time starts
  SlipDetectorState slip_detector;  // where the previous segment's slip detection stopped
};

struct ShearRunControl {
  int threads = 0;                       // for the layer restored from a resume point
  std::function<bool()> stop_requested;  // polled between chunks of steps
  std::function<void(double fraction)> progress;
  // A resume point is saved when either is due (and always on a stop request).
  std::chrono::seconds checkpoint_every{60};  // wall clock
  std::uint64_t checkpoint_every_steps = 0;   // steps of shear; 0: by the clock only
};

struct ShearRunResult {
  dem::ShearedLayer layer;       // at the end of the run
  std::uint64_t steps = 0;       // of the whole run (also those before a resume)
  std::uint64_t resumed_at = 0;  // steps already done when this invocation started
  bool resumed = false;
  std::size_t first_snapshot = 0;
  std::size_t snapshot_count = 0;
  double time_origin = 0;
  SlipDetectorState slip_detector;  // at the end, for the next segment
  double max_inertial_number = 0;   // over the whole shear so far (the layer's monitor)
  double seconds = 0;               // wall time of this invocation's steps
};

// Thrown when a stop was requested, after the resume point was saved.
class ShearRunStopped : public std::runtime_error {
 public:
  ShearRunStopped() : std::runtime_error("stopped on request; resumes from its checkpoint") {}
};

// Runs the shear in `directory` from its resume point if it has one, else from start(). With
// sampling.interval > 0, snapshots are also taken through every slip (layer/slip_recorder.hpp),
// numbered with the regular ones in time order.
ShearRunResult run_shear(const std::filesystem::path& directory,
                         const std::function<ShearStart()>& start, const ShearRunControl& control,
                         const SlipSampling& sampling = {});

// Removes the resume points of `directory` (their records, checkpoints and queues).
void remove_resume_point(const std::filesystem::path& directory);

}  // namespace gsx::layer

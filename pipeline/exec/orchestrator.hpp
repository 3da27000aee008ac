#pragma once
// What every executor shares (docs/pipeline.md, "Executors"): the workdir's lock, the store as the
// only writer, the reconciliation of the workdir with the plan (done stages verified by SHA-256 and
// ingested, damaged ones sent back to pending), the state of each stage, stage.json for the stages
// about to run, the ingestion of a finished stage, failures with their log and the skipping of
// their dependants, progress and the summary. The executors (local_executor, slurm_executor) only
// launch, watch and cancel stages.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dag/plan.hpp"
#include "exec/progress_display.hpp"
#include "exec/workdir.hpp"
#include "experiment/experiment.hpp"
#include "stages/artifact_check.hpp"
#include "store/results_store.hpp"

namespace gsx::exec {

struct StageFailure {
  std::string name;
  std::string key;
  int exit_code = 0;
  std::string log_path;
  std::string log_tail;
};

struct RunSummary {
  std::size_t total = 0;
  std::size_t done = 0;
  std::size_t failed = 0;
  std::size_t skipped = 0;
  std::size_t pending = 0;
  std::size_t queued = 0;      // left with the scheduler (submitted, not finished)
  std::size_t recomputed = 0;  // done stages whose artifacts were damaged
  bool interrupted = false;
  std::vector<StageFailure> failures;
};

// How a launched stage ended, as its executor saw it.
struct StageEnd {
  enum class Kind {
    exited,       // the worker exited (exit_code); done if it left a valid manifest
    interrupted,  // checkpointed and stopped, or lost: to be started again now
    stopped,      // cancelled from outside: pending until the next gsx run
  };
  std::size_t index = 0;
  Kind kind = Kind::exited;
  int exit_code = 0;
  std::optional<double> cpu_seconds;  // the executor's own measure, when it has one
  std::optional<std::int64_t> peak_memory_bytes;
  std::string reason;  // for interrupted and stopped: what the scheduler said
};

class Orchestrator {
 public:
  // Takes the workdir's lock (throws WorkdirLocked), records experiment, runs and plan in the
  // store, removes the directories of the stages in `rerun` (exec/stage_selection.hpp) and
  // reconciles every stage with its directory.
  Orchestrator(
      const experiment::Experiment& experiment, const dag::Plan& plan, const Workdir& workdir,
      std::string physics_version, int retries, const std::vector<std::size_t>& rerun = {},
      stages::ArtifactCheck artifact_check = stages::ArtifactCheck::unchanged_files_trusted);

  const dag::Plan& plan() const { return plan_; }
  const experiment::Experiment& experiment() const { return experiment_; }
  const Workdir& workdir() const { return workdir_; }
  std::filesystem::path stage_dir(std::size_t index) const;
  std::string stage_name(std::size_t index) const;

  store::StageStatus state(std::size_t index) const { return slots_[index].state; }
  // Pending and not held back (a stage stopped from outside waits for the next gsx run).
  bool launchable(std::size_t index) const;
  bool inputs_done(std::size_t index) const;
  bool any_launchable_with_inputs_done() const;

  // Writes the stage's stage.json (for `threads` threads) before an executor starts it.
  void prepare(std::size_t index, int threads);
  // The stage was handed to a process (pid, host) or a scheduler (job id, "slurm"), as gsx status
  // shows it; `new_attempt` false for a job of an earlier gsx run found still queued.
  void mark_started(std::size_t index, std::int64_t id, const std::string& where,
                    bool new_attempt = true);
  // Ingests a finished stage, or records why it did not finish; `stopping`: the run is being
  // interrupted, so a failure is an interruption.
  void finish(const StageEnd& end, bool stopping);

  RunProgress progress() const;
  // Stages still running (with a scheduler: submitted, not finished) count as queued.
  RunSummary summary(bool interrupted) const;
  std::size_t recomputed() const { return recomputed_; }

 private:
  struct Slot {
    store::StageStatus state = store::StageStatus::pending;
    bool held = false;
    int failures_here = 0;
    std::chrono::steady_clock::time_point started{};
  };
  void reconcile();
  // Ingests a stage's rows; false (the stage failed, with the reason and how to recover) when its
  // output cannot be read, so that one bad stage never stops the others.
  bool ingest(std::size_t index, const stages::Manifest& manifest);
  void fail(std::size_t index, int exit_code, const std::string& reason);
  void skip_dependants(std::size_t failed);
  // With execution.prune_snapshots: prunes a done shear stage's snapshots once every analyze
  // stage of the plan reading them is done (exec/snapshot_pruning.hpp).
  void prune_if_consumed(std::size_t shear);
  // A done shear stage whose snapshots were pruned goes back to pending when an analyze stage
  // reading it is pending; true if it did.
  bool recompute_if_pruned_and_needed(std::size_t shear);
  std::optional<std::int64_t> seed_of(std::size_t index) const;

  const experiment::Experiment& experiment_;
  const dag::Plan& plan_;
  Workdir workdir_;
  std::string physics_version_;
  int retries_;
  stages::ArtifactCheck artifact_check_;
  WorkdirLock lock_;
  store::ResultsStore store_;
  std::vector<Slot> slots_;
  std::size_t recomputed_ = 0;
  std::vector<StageFailure> failures_;
};

// The last lines of a log file, for failure reports.
std::string log_tail(const std::filesystem::path& log, std::size_t lines);

}  // namespace gsx::exec

#pragma once
// `gsx run`: records the experiment and its DAG in the workdir's store (exec/orchestrator.hpp),
// then hands every stage that is not done to an executor (exec/executor.hpp) and ingests what it
// finishes: the local executor runs ready stages concurrently within `jobs` cores as worker child
// processes; the slurm executor submits them all as dependent batch jobs. Failed stages are
// reported with their log, their dependants skipped, independent work continued. Running it again
// resumes: done stages are verified by SHA-256 and skipped, corrupted ones recomputed, stale
// "running" records reset, queued SLURM jobs adopted.
#include <chrono>
#include <vector>

#include "dag/plan.hpp"
#include "exec/executor.hpp"
#include "exec/orchestrator.hpp"
#include "exec/workdir.hpp"
#include "experiment/experiment.hpp"
#include "stages/artifact_check.hpp"

namespace gsx::exec {

struct RunOptions {
  int retries = 0;
  bool terminal = false;  // progress bar instead of periodic log lines
  std::string physics_version;
  // Wait until every stage has ended; false (slurm without --follow): return once submitted.
  bool follow = true;
  // After the first interrupt, how long running stages get to checkpoint before SIGKILL.
  std::chrono::seconds stop_grace{120};
  // Stages recomputed from their start (exec/stage_selection.hpp: with their dependants).
  std::vector<std::size_t> rerun;
  // How done stages' artifacts are checked (gsx run --verify: every byte).
  stages::ArtifactCheck artifact_check = stages::ArtifactCheck::unchanged_files_trusted;
};

// Throws WorkdirLocked when another gsx run owns the workdir.
RunSummary run_experiment(const experiment::Experiment& experiment, const dag::Plan& plan,
                          const Workdir& workdir, const RunOptions& options, Executor& executor);

}  // namespace gsx::exec

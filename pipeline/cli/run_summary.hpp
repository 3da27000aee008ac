#pragma once
// How `gsx run` and `gsx import` end: the run's summary in the log, and its exit code.
#include "exec/orchestrator.hpp"
#include "exec/workdir.hpp"
#include "experiment/experiment.hpp"

namespace gsx::cli {

// Logs what was done, failed, skipped and is left, and returns kOk, kFailure (a stage failed)
// or kInterrupted.
int log_run_summary(const experiment::Experiment& experiment, const exec::RunSummary& summary,
                    const exec::Workdir& workdir);

}  // namespace gsx::cli

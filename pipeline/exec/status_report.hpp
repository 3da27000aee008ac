#pragma once
// `gsx status`: per run and per stage, state, progress and ETA, from the database (read-only)
// and the running stages' progress files; for stages submitted to SLURM, the job id and what the
// scheduler says of it beside the workdir's truth (a stage with a manifest is finished, whatever
// the scheduler says; "finished" until gsx run ingests it).
#include <string>
#include <vector>

#include "exec/workdir.hpp"

namespace gsx::exec {

struct StageStatusLine {
  std::string key;
  std::string kind;
  std::string role;
  std::string status;
  int attempts = 0;
  double progress = 0.0;
  double eta_seconds = -1.0;
  std::string where;  // host:pid of a running stage, or its SLURM job and the job's state
  std::string error;  // first line of the error of a failed stage
};

struct RunStatus {
  std::string label;
  std::size_t total = 0;
  std::size_t done = 0;
  std::size_t running = 0;
  std::size_t failed = 0;
  std::size_t skipped = 0;
  std::string state;          // done, running, failed, pending, partial
  double eta_seconds = -1.0;  // of its running stage(s)
  std::vector<StageStatusLine> stages;
};

struct WorkdirStatus {
  std::string experiment;
  std::string last_run_at;
  bool run_active = false;  // a gsx run holds the workdir lock
  std::vector<RunStatus> runs;
};

// The newest experiment in the workdir unless `experiment_name` is given. Throws
// std::runtime_error when there is no database or no such experiment.
WorkdirStatus read_status(const Workdir& workdir, const std::string& experiment_name);
std::string format_status(const WorkdirStatus& status, bool all_stages);

}  // namespace gsx::exec

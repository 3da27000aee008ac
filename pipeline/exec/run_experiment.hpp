#pragma once
// `gsx run`: records the experiment and its DAG in the workdir's store, then runs every stage that
// is not done on the local executor: ready stages concurrently within `jobs` cores, each as a
// worker child process; failed stages reported with their log, their dependants skipped,
// independent work continued. Running it again resumes: done stages are verified by SHA-256 and
// skipped, corrupted ones recomputed, stale "running" records reset.
#include <filesystem>
#include <string>
#include <vector>

#include "dag/plan.hpp"
#include "exec/workdir.hpp"
#include "experiment/experiment.hpp"

namespace gsx::exec {

struct RunOptions {
  int jobs = 1;
  int retries = 0;
  // The worker command; "--stage <dir>" is appended for each stage.
  std::vector<std::string> worker_command;
  bool terminal = false;  // progress bar instead of periodic log lines
  std::string physics_version;
};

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
  std::size_t recomputed = 0;  // done stages whose artifacts were damaged
  bool interrupted = false;
  std::vector<StageFailure> failures;
};

// Throws WorkdirLocked when another gsx run owns the workdir.
RunSummary run_experiment(const experiment::Experiment& experiment, const dag::Plan& plan,
                          const Workdir& workdir, const RunOptions& options);

// The last lines of a log file, for failure reports.
std::string log_tail(const std::filesystem::path& log, std::size_t lines);

}  // namespace gsx::exec

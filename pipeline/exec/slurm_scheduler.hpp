#pragma once
// SLURM as gsx uses it, through its commands (sbatch, squeue, scontrol, scancel) with argv, never a
// shell string. Behaviour designed for (docs/cluster.md): without accounting only squeue and
// scontrol answer, and only for jobs younger than MinJobAge; a job the scheduler forgot is not an
// error here, the workdir's manifests say what is done.
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace gsx::exec {

struct SlurmSubmission {
  std::string job_name;
  std::filesystem::path directory;  // the stage's: --chdir, and --output=<dir>/stage.log
  int cpus = 1;
  std::vector<std::string> after_ok;  // job ids this job waits for
  std::string partition;
  std::string account;
  std::string qos;
  std::optional<double> time_limit_seconds;
  double signal_before_limit_seconds = 300.0;
  std::vector<std::string> extra_args;
  std::filesystem::path batch_script;  // runs its arguments (slurm_batch_script_text)
  std::vector<std::string> command;    // the worker's argv
};

struct SlurmJobEnd {
  std::string state;   // COMPLETED, FAILED, CANCELLED, TIMEOUT, ... or "" when forgotten
  std::string reason;  // e.g. DependencyNeverSatisfied for a job cancelled with its input
  int exit_code = 0;
};

// Failures to reach the scheduler (a command missing or failing).
class SchedulerUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// The scheduler's commands cannot be started at all (SLURM not installed, not on PATH): the
// machine's failure, not the scheduler's (exit code kEnvironment where it stops a command).
class SchedulerMissing : public SchedulerUnavailable {
 public:
  using SchedulerUnavailable::SchedulerUnavailable;
};

// The text of the batch script every job runs: it executes its arguments, so nothing the user
// wrote is ever parsed by a shell.
std::string slurm_batch_script_text();
// sbatch's argument list for a submission (exposed for tests).
std::vector<std::string> sbatch_arguments(const SlurmSubmission& submission);
// "D-HH:MM:SS", whole minutes rounded up (SLURM's resolution).
std::string slurm_time(double seconds);
// Pending or running: the scheduler still owes this job a run.
bool slurm_state_is_live(const std::string& state);

class SlurmScheduler {
 public:
  // Returns the job id; throws SchedulerUnavailable with sbatch's message.
  std::string submit(const SlurmSubmission& submission) const;
  // State of every job of this user the scheduler remembers, by job id.
  std::map<std::string, std::string> job_states() const;
  // The pending or running jobs of this user by their working directory (a stage's, --chdir):
  // where a stage's job record was lost, the scheduler still says which job runs it.
  std::map<std::filesystem::path, std::string> live_jobs_by_directory() const;
  // How a job ended, from scontrol (state "" when the scheduler no longer knows it).
  SlurmJobEnd job_end(const std::string& job_id) const;
  void cancel(const std::vector<std::string>& job_ids) const;
};

}  // namespace gsx::exec

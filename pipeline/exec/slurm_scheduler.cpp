#include "exec/slurm_scheduler.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "exec/command_output.hpp"

namespace gsx::exec {
namespace {

CommandOutput run_slurm(const std::vector<std::string>& argv) {
  CommandOutput output = run_command(argv);
  if (output.exit_code == 127) {
    throw SchedulerMissing(
        fmt::format("cannot run {}: is SLURM installed on this machine?", argv.front()));
  }
  return output;
}

std::string first_line(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

// sbatch expands %j, %x ... in --output; "%%" is a literal "%", and a name with a backslash is
// taken as it is.
std::string output_pattern(const std::filesystem::path& path) {
  const std::string text = path.string();
  if (text.find('\\') != std::string::npos) return text;
  std::string escaped;
  for (char c : text) {
    escaped += c;
    if (c == '%') escaped += '%';
  }
  return escaped;
}

// The value of `Key=` in a one-line scontrol record.
std::string field(const std::string& record, const std::string& key) {
  std::istringstream in(record);
  std::string token;
  while (in >> token) {
    if (token.rfind(key + "=", 0) == 0) return token.substr(key.size() + 1);
  }
  return "";
}

}  // namespace

std::string slurm_batch_script_text() {
  return "#!/bin/sh\n"
         "# A gsx stage as a SLURM batch job (written by gsx run --executor slurm). Its arguments\n"
         "# are the worker's command, passed by sbatch as they are; exec makes the worker the\n"
         "# job's batch step, so SIGTERM before the time limit reaches it and it checkpoints.\n"
         "exec \"$@\"\n";
}

std::string slurm_time(double seconds) {
  const auto minutes = static_cast<long long>(std::ceil(std::max(seconds, 60.0) / 60.0 - 1e-9));
  return fmt::format("{}-{:02d}:{:02d}:00", minutes / 1440, (minutes / 60) % 24, minutes % 60);
}

bool slurm_state_is_live(const std::string& state) {
  for (const char* live :
       {"PENDING", "CONFIGURING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED", "REQUEUE_FED",
        "REQUEUE_HOLD", "RESIZING", "SIGNALING", "STAGE_OUT", "STOPPED", "RESV_DEL_HOLD"}) {
    if (state == live) return true;
  }
  return false;
}

std::vector<std::string> sbatch_arguments(const SlurmSubmission& s) {
  std::vector<std::string> args{
      "sbatch",
      "--parsable",
      "--job-name=" + s.job_name,
      "--nodes=1",
      "--ntasks=1",
      fmt::format("--cpus-per-task={}", s.cpus),
      "--chdir=" + s.directory.string(),
      "--output=" + output_pattern(s.directory / "stage.log"),
      "--open-mode=append",
      fmt::format("--export=ALL,OMP_NUM_THREADS={}", s.cpus),
      "--kill-on-invalid-dep=yes",
      fmt::format("--signal=B:TERM@{}", std::lround(s.signal_before_limit_seconds))};
  if (!s.after_ok.empty()) {
    std::string dependency = "--dependency=afterok";
    for (const auto& id : s.after_ok) dependency += ":" + id;
    args.push_back(dependency);
  }
  if (s.time_limit_seconds) args.push_back("--time=" + slurm_time(*s.time_limit_seconds));
  if (!s.partition.empty()) args.push_back("--partition=" + s.partition);
  if (!s.account.empty()) args.push_back("--account=" + s.account);
  if (!s.qos.empty()) args.push_back("--qos=" + s.qos);
  args.insert(args.end(), s.extra_args.begin(), s.extra_args.end());
  args.push_back(s.batch_script.string());
  args.insert(args.end(), s.command.begin(), s.command.end());
  return args;
}

std::string SlurmScheduler::submit(const SlurmSubmission& submission) const {
  const CommandOutput output = run_slurm(sbatch_arguments(submission));
  // --parsable prints "jobid" or "jobid;cluster".
  const std::string id = first_line(output.out).substr(0, output.out.find(';'));
  if (!output.ok() || id.empty() || id.find_first_not_of("0123456789_") != std::string::npos) {
    throw SchedulerUnavailable(
        fmt::format("sbatch refused {}: {}", submission.job_name,
                    first_line(output.err.empty() ? output.out : output.err)));
  }
  return id;
}

std::map<std::string, std::string> SlurmScheduler::job_states() const {
  const CommandOutput output =
      run_slurm({"squeue", "--me", "--noheader", "--states=all", "--array", "--format=%i|%T"});
  if (!output.ok()) {
    throw SchedulerUnavailable("squeue cannot list the jobs: " + first_line(output.err));
  }
  std::map<std::string, std::string> states;
  std::istringstream in(output.out);
  std::string line;
  while (std::getline(in, line)) {
    const auto bar = line.find('|');
    if (bar == std::string::npos) continue;
    states[line.substr(0, bar)] = line.substr(bar + 1);
  }
  return states;
}

std::map<std::filesystem::path, std::string> SlurmScheduler::live_jobs_by_directory() const {
  const CommandOutput output =
      run_slurm({"squeue", "--me", "--noheader", "--array", "--format=%i|%T|%Z"});
  if (!output.ok()) {
    throw SchedulerUnavailable("squeue cannot list the jobs: " + first_line(output.err));
  }
  std::map<std::filesystem::path, std::string> jobs;
  std::istringstream in(output.out);
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find('|');
    const auto second = line.find('|', first == std::string::npos ? first : first + 1);
    if (second == std::string::npos) continue;
    if (!slurm_state_is_live(line.substr(first + 1, second - first - 1))) continue;
    jobs[std::filesystem::path(line.substr(second + 1)).lexically_normal()] = line.substr(0, first);
  }
  return jobs;
}

SlurmJobEnd SlurmScheduler::job_end(const std::string& job_id) const {
  const CommandOutput output = run_slurm({"scontrol", "--oneliner", "show", "job", job_id});
  if (!output.ok()) return {};  // forgotten (older than MinJobAge, or a restarted controller)
  SlurmJobEnd end;
  end.state = field(output.out, "JobState");
  end.reason = field(output.out, "Reason");
  const std::string exit = field(output.out, "ExitCode");  // "status:signal"
  try {
    const int status = std::stoi(exit.substr(0, exit.find(':')));
    const int signal = std::stoi(exit.substr(exit.find(':') + 1));
    end.exit_code = signal != 0 ? 128 + signal : status;
  } catch (const std::exception&) {
    end.exit_code = 0;
  }
  return end;
}

void SlurmScheduler::cancel(const std::vector<std::string>& job_ids) const {
  if (job_ids.empty()) return;
  std::vector<std::string> argv{"scancel"};
  argv.insert(argv.end(), job_ids.begin(), job_ids.end());
  run_slurm(argv);  // a job that ended meanwhile is not an error
}

}  // namespace gsx::exec

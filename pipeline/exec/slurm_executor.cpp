#include "exec/slurm_executor.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "stages/manifest.hpp"
#include "util/atomic_file.hpp"

namespace gsx::exec {
namespace {

using store::StageStatus;

std::filesystem::path batch_script(const Workdir& workdir) {
  return workdir.root / "slurm" / "stage_job.sh";
}

void write_batch_script(const Workdir& workdir) {
  const auto path = batch_script(workdir);
  std::filesystem::create_directories(path.parent_path());
  const std::string text = slurm_batch_script_text();
  if (!std::filesystem::exists(path) || util::read_text_file(path) != text) {
    util::write_file_atomically(path, text);
  }
  std::filesystem::permissions(
      path, std::filesystem::perms::owner_all | std::filesystem::perms::group_read |
                std::filesystem::perms::group_exec | std::filesystem::perms::others_read |
                std::filesystem::perms::others_exec);
}

bool contains(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

}  // namespace

SlurmExecutor::SlurmExecutor(experiment::SlurmSettings settings,
                             std::vector<std::string> worker_command)
    : settings_(std::move(settings)), worker_command_(std::move(worker_command)) {}

void SlurmExecutor::adopt(Orchestrator& run) {
  rebuild_unreadable_slurm_jobs(run.workdir().stages(), scheduler_);
  const auto states = scheduler_.job_states();
  for (std::size_t i = 0; i < run.plan().size(); ++i) {
    if (run.state(i) != StageStatus::pending) continue;
    const auto record = read_slurm_job(run.stage_dir(i));
    if (!record) continue;
    const auto listed = states.find(record->job_id);
    const bool live = listed != states.end() && slurm_state_is_live(listed->second);
    if (!live) {
      const SlurmJobEnd end = scheduler_.job_end(record->job_id);
      spdlog::info("{}: job {} ended ({}{}) without finishing the stage; resubmitting",
                   run.stage_name(i), record->job_id, end.state.empty() ? "forgotten" : end.state,
                   end.state.empty() ? "" : fmt::format(", exit {}", end.exit_code));
      continue;
    }
    // Still queued: keep it only if it waits for the jobs its inputs have now.
    bool waits_for_current_inputs = true;
    for (std::size_t k : run.plan().input_indices(i)) {
      if (run.state(k) == StageStatus::done) continue;
      const auto input = jobs_.find(k);
      if (input == jobs_.end() || !contains(record->depends_on, input->second.job_id)) {
        waits_for_current_inputs = false;
      }
    }
    if (!waits_for_current_inputs) {
      spdlog::info("{}: job {} waits for an input that is resubmitted; cancelling it",
                   run.stage_name(i), record->job_id);
      scheduler_.cancel({record->job_id});
      continue;
    }
    jobs_[i] = *record;
    run.mark_started(i, slurm_job_number(record->job_id), "slurm", false);
    spdlog::info("{}: job {} is {}; not submitted again", run.stage_name(i), record->job_id,
                 listed->second);
  }
}

void SlurmExecutor::cancel_queued_dependants(Orchestrator& run, std::size_t index) {
  std::vector<std::size_t> todo{index};
  std::vector<std::string> cancelled;
  while (!todo.empty()) {
    const std::size_t i = todo.back();
    todo.pop_back();
    for (std::size_t d : run.plan().dependents(i)) {
      const auto job = jobs_.find(d);
      if (job == jobs_.end()) continue;
      cancelled.push_back(job->second.job_id);
      jobs_.erase(job);
      StageEnd end;
      end.index = d;
      end.kind = StageEnd::Kind::interrupted;
      end.reason = "an input was resubmitted";
      deferred_.push_back(end);
      todo.push_back(d);
    }
  }
  scheduler_.cancel(cancelled);
}

void SlurmExecutor::submit(Orchestrator& run, std::size_t index) {
  const auto& stage = run.plan().stage(index);
  const auto dir = run.stage_dir(index);
  run.prepare(index, stage.threads);
  SlurmSubmission submission;
  submission.job_name = fmt::format("gsx:{}:{}", run.experiment().name, run.stage_name(index));
  submission.directory = dir;
  submission.cpus = stage.threads;
  for (std::size_t k : run.plan().input_indices(index)) {
    if (run.state(k) != StageStatus::done) submission.after_ok.push_back(jobs_.at(k).job_id);
  }
  submission.partition = settings_.partition;
  submission.account = settings_.account;
  submission.qos = settings_.qos;
  const auto limit = settings_.time_limit_seconds.find(std::string(dag::kind_name(stage.kind)));
  if (limit != settings_.time_limit_seconds.end()) submission.time_limit_seconds = limit->second;
  submission.signal_before_limit_seconds = settings_.signal_before_limit_seconds;
  submission.extra_args = settings_.extra_args;
  submission.batch_script = batch_script(run.workdir());
  submission.command = worker_command_;
  submission.command.push_back("--stage");
  submission.command.push_back(dir.string());
  const std::string job_id = scheduler_.submit(submission);
  SlurmJobRecord record{job_id, submission.after_ok, utc_now()};
  write_slurm_job(dir, record);
  jobs_[index] = record;
  run.mark_started(index, slurm_job_number(job_id), "slurm");
  spdlog::info("submitted: {} as job {}{}", run.stage_name(index), job_id,
               submission.after_ok.empty()
                   ? ""
                   : " (after " + submission.after_ok.front() +
                         (submission.after_ok.size() > 1 ? " ..." : "") + ")");
}

void SlurmExecutor::launch(Orchestrator& run) {
  if (detached_) return;
  if (!adopted_) {
    write_batch_script(run.workdir());
    adopt(run);
    adopted_ = true;
  }
  // Jobs of stages skipped because an input failed (SLURM cancels them too, within a second).
  std::vector<std::string> unneeded;
  for (auto it = jobs_.begin(); it != jobs_.end();) {
    if (run.state(it->first) == StageStatus::skipped) {
      unneeded.push_back(it->second.job_id);
      it = jobs_.erase(it);
    } else {
      ++it;
    }
  }
  scheduler_.cancel(unneeded);
  for (std::size_t i = 0; i < run.plan().size(); ++i) {
    if (!run.launchable(i) || jobs_.count(i) > 0) continue;
    const auto inputs = run.plan().input_indices(i);
    const bool inputs_underway = std::all_of(inputs.begin(), inputs.end(), [&](std::size_t k) {
      return run.state(k) == StageStatus::done || jobs_.count(k) > 0;
    });
    if (!inputs_underway) continue;
    cancel_queued_dependants(run, i);
    submit(run, i);
  }
}

StageEnd SlurmExecutor::ended(Orchestrator& run, std::size_t index, const std::string& job_id,
                              const std::string& listed_state) const {
  StageEnd end;
  end.index = index;
  try {
    if (stages::read_manifest(run.stage_dir(index))) return end;  // exited 0: ingested
  } catch (const std::exception& e) {
    spdlog::warn("{}", e.what());  // an unreadable manifest: the stage did not finish
  }
  SlurmJobEnd job = scheduler_.job_end(job_id);
  if (job.state.empty()) job.state = listed_state;
  end.reason =
      fmt::format("job {} {}", job_id, job.state.empty() ? "forgotten by SLURM" : job.state);
  if (job.state.empty() || job.state == "TIMEOUT" || job.state == "PREEMPTED" ||
      job.state == "NODE_FAIL" || job.state == "BOOT_FAIL" || job.state == "DEADLINE" ||
      (job.state == "CANCELLED" && job.reason == "DependencyNeverSatisfied")) {
    end.kind = StageEnd::Kind::interrupted;
  } else if (job.state == "CANCELLED") {
    end.kind = StageEnd::Kind::stopped;
  } else {
    end.kind = StageEnd::Kind::exited;
    end.exit_code = job.exit_code == 0 ? 1 : job.exit_code;  // no manifest: not a success
  }
  return end;
}

std::vector<StageEnd> SlurmExecutor::collect(Orchestrator& run) {
  std::vector<StageEnd> ends = std::move(deferred_);
  deferred_.clear();
  if (detached_ || jobs_.empty()) return ends;
  std::map<std::string, std::string> states;
  try {
    states = scheduler_.job_states();
  } catch (const SchedulerUnavailable& e) {
    spdlog::warn("{}; asking again", e.what());
    return ends;
  }
  for (auto it = jobs_.begin(); it != jobs_.end();) {
    const auto listed = states.find(it->second.job_id);
    const std::string state = listed == states.end() ? "" : listed->second;
    // A manifest is the stage's last write: it may appear while the job is still COMPLETING.
    if (slurm_state_is_live(state) &&
        !std::filesystem::exists(run.stage_dir(it->first) / stages::kManifestFile)) {
      ++it;
      continue;
    }
    ends.push_back(ended(run, it->first, it->second.job_id, state));
    it = jobs_.erase(it);
  }
  return ends;
}

void SlurmExecutor::stop(bool) {
  detached_ = true;
  jobs_.clear();
  deferred_.clear();
}

}  // namespace gsx::exec

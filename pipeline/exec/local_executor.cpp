#include "exec/local_executor.hpp"

#include <csignal>

#include "exec/child_process.hpp"

namespace gsx::exec {

LocalExecutor::LocalExecutor(int jobs, std::vector<std::string> worker_command)
    : jobs_(jobs), free_threads_(jobs), worker_command_(std::move(worker_command)) {}

void LocalExecutor::launch(Orchestrator& run) {
  for (std::size_t i = 0; i < run.plan().size(); ++i) {
    if (!run.launchable(i) || !run.inputs_done(i)) continue;
    const int threads = std::min(run.plan().stage(i).threads, jobs_);
    if (threads > free_threads_) continue;
    run.prepare(i, threads);
    const auto dir = run.stage_dir(i);
    std::vector<std::string> argv = worker_command_;
    argv.push_back("--stage");
    argv.push_back(dir.string());
    const pid_t pid = spawn_child(argv, dir / "stage.log", threads);
    running_.push_back({i, pid, threads});
    free_threads_ -= threads;
    run.mark_started(i, pid, host_name());
  }
}

std::vector<StageEnd> LocalExecutor::collect(Orchestrator&) {
  std::vector<StageEnd> ends;
  while (auto exit = reap_child()) {
    const auto it = std::find_if(running_.begin(), running_.end(),
                                 [&](const Child& c) { return c.pid == exit->pid; });
    if (it == running_.end()) continue;
    StageEnd end;
    end.index = it->index;
    end.exit_code = exit->exit_code;
    // The orchestrator's own measure of the child, which also counts its start-up.
    end.cpu_seconds = exit->cpu_seconds;
    end.peak_memory_bytes = exit->peak_memory_bytes;
    free_threads_ += it->threads;
    running_.erase(it);
    ends.push_back(end);
  }
  return ends;
}

void LocalExecutor::stop(bool force) {
  for (const auto& child : running_) ::kill(child.pid, force ? SIGKILL : SIGTERM);
}

}  // namespace gsx::exec

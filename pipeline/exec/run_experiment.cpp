#include "exec/run_experiment.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <thread>

#include "exec/progress_display.hpp"

namespace gsx::exec {
namespace {

using Clock = std::chrono::steady_clock;

std::atomic<int> g_stop_signals{0};
extern "C" void on_stop_signal(int) {
  g_stop_signals.fetch_add(1);
}

// SIGINT and SIGTERM counted while the run lasts, the previous handlers restored after.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signals.store(0);
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  int count() const { return g_stop_signals.load(); }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace

RunSummary run_experiment(const experiment::Experiment& experiment, const dag::Plan& plan,
                          const Workdir& workdir, const RunOptions& options, Executor& executor) {
  Orchestrator run(experiment, plan, workdir, options.physics_version, options.retries,
                   options.rerun, options.artifact_check);
  const StopSignals signals;
  if (run.any_launchable_with_inputs_done()) spdlog::info("running {}", experiment.name);
  ProgressDisplay display(options.terminal, std::chrono::seconds(10));
  bool stopping = false;
  bool forced = false;
  auto deadline = Clock::time_point::max();
  auto last_display = Clock::time_point{};
  while (true) {
    const int stop_requests = signals.count();
    if (stop_requests > 0 && !stopping) {
      stopping = true;
      deadline = Clock::now() + options.stop_grace;
      display.clear();
      spdlog::warn("stopping: asking {} running stage(s) to checkpoint and exit",
                   executor.active());
      executor.stop(false);
    }
    if (stopping && !forced && (stop_requests > 1 || Clock::now() > deadline)) {
      forced = true;
      executor.stop(true);
    }
    if (!stopping) executor.launch(run);
    if (!options.follow) break;
    const auto ends = executor.collect(run);
    if (!ends.empty()) display.clear();
    for (const auto& end : ends) run.finish(end, stopping);
    // Nothing underway: go on only if a stage came back (a retry) and can start now.
    if (executor.active() == 0 && ends.empty() &&
        (stopping || !run.any_launchable_with_inputs_done())) {
      break;
    }
    if (Clock::now() - last_display > std::chrono::milliseconds(500)) {
      last_display = Clock::now();
      display.update(run.progress());
    }
    std::this_thread::sleep_for(executor.poll_interval());
  }
  display.clear();
  return run.summary(stopping);
}

}  // namespace gsx::exec

#include "exec/run_experiment.hpp"

#include <spdlog/spdlog.h>
#include <sys/types.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <deque>
#include <fstream>
#include <thread>

#include "dag/plan_format.hpp"
#include "exec/child_process.hpp"
#include "exec/progress_display.hpp"
#include "exec/worker.hpp"
#include "stages/manifest.hpp"
#include "stages/stage_context.hpp"
#include "store/results_store.hpp"
#include "util/atomic_file.hpp"

namespace gsx::exec {
namespace {

using stages::damaged_artifacts;
using stages::kManifestFile;
using stages::Manifest;
using stages::read_manifest;

using Clock = std::chrono::steady_clock;

std::atomic<int> g_stop_signals{0};
extern "C" void on_stop_signal(int) {
  g_stop_signals.fetch_add(1);
}

using store::StageStatus;

struct Slot {
  StageStatus state = StageStatus::pending;
  pid_t pid = 0;
  int failures_here = 0;
  int threads = 1;
  Clock::time_point started{};
};

std::optional<std::int64_t> seed_of(const dag::Stage& stage,
                                    const experiment::Experiment& experiment) {
  return experiment.runs[stage.placements.front().run].seed;
}

void write_spec(const std::filesystem::path& dir, const dag::Stage& stage, int threads,
                const std::string& physics_version) {
  std::filesystem::create_directories(dir);
  const stages::StageSpec spec{stage.key,    stage.kind, stage.params,
                               stage.inputs, threads,    physics_version};
  const std::string text = spec.to_json().dump(2) + "\n";
  const auto path = dir / stages::kStageSpecFile;
  if (std::filesystem::exists(path) && util::read_text_file(path) == text) return;
  util::write_file_atomically(path, text);
}

void copy_figures(const std::filesystem::path& stage_dir, const Manifest& manifest,
                  const Workdir& workdir) {
  std::filesystem::create_directories(workdir.figures());
  for (const auto& artifact : manifest.artifacts) {
    const auto extension = std::filesystem::path(artifact.path).extension();
    if (extension != ".svg" && extension != ".png") continue;
    util::write_file_atomically(workdir.figures() / std::filesystem::path(artifact.path).filename(),
                                util::read_text_file(stage_dir / artifact.path));
  }
}

RunningStageProgress read_progress(const std::filesystem::path& dir, std::string name,
                                   Clock::time_point started) {
  RunningStageProgress p{std::move(name), 0.0,
                         std::chrono::duration<double>(Clock::now() - started).count()};
  try {
    const auto j = nlohmann::json::parse(util::read_text_file(dir / stages::kProgressFile));
    p.fraction = j.at("fraction").get<double>();
    p.elapsed_seconds = j.at("elapsed_seconds").get<double>();
  } catch (const std::exception&) {
    // No progress written yet.
  }
  return p;
}

}  // namespace

std::string log_tail(const std::filesystem::path& log, std::size_t lines) {
  std::ifstream in(log);
  std::deque<std::string> tail;
  std::string line;
  while (std::getline(in, line)) {
    tail.push_back(line);
    if (tail.size() > lines) tail.pop_front();
  }
  std::string text;
  for (const auto& l : tail) text += l + "\n";
  return text;
}

RunSummary run_experiment(const experiment::Experiment& experiment, const dag::Plan& plan,
                          const Workdir& workdir, const RunOptions& options) {
  std::filesystem::create_directories(workdir.stages());
  WorkdirLock lock(workdir);
  if (lock.taken_over_from()) {
    spdlog::warn("took over the lock of {}, which is no longer running", *lock.taken_over_from());
  }
  g_stop_signals.store(0);
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  struct sigaction old_int {
  }, old_term{};
  sigaction(SIGINT, &action, &old_int);
  sigaction(SIGTERM, &action, &old_term);

  auto store = store::ResultsStore::open_for_writing(workdir.database());
  const std::int64_t experiment_id = store.record_experiment(experiment, utc_now());
  const auto run_ids = store.record_runs(experiment_id, experiment);
  store.record_plan(plan, run_ids, options.physics_version, "stages");
  auto records = store.stage_records();

  RunSummary summary;
  summary.total = plan.size();
  std::vector<Slot> slots(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const auto& stage = plan.stage(i);
    const auto dir = workdir.stage(stage.key);
    const auto& record = records.at(stage.key);
    std::optional<Manifest> manifest;
    try {
      manifest = read_manifest(dir);
    } catch (const std::exception& e) {
      spdlog::warn("{}; recomputing the stage", e.what());
    }
    if (manifest) {
      const auto damaged = damaged_artifacts(dir, *manifest);
      if (damaged.empty()) {
        if (record.status != StageStatus::done) {
          store.ingest(dir, *manifest, experiment, seed_of(stage, experiment));
          if (stage.kind == dag::StageKind::report) copy_figures(dir, *manifest, workdir);
        }
        slots[i].state = StageStatus::done;
        continue;
      }
      spdlog::warn("{} ({}): artifact {} does not match its SHA-256; recomputing",
                   dag::describe_stage(stage, experiment), stage.key.substr(0, 12),
                   damaged.front());
      std::filesystem::remove(dir / kManifestFile);
      ++summary.recomputed;
    }
    if (record.status != StageStatus::pending) store.mark_status(stage.key, StageStatus::pending);
  }

  const bool any_waiting = std::any_of(
      slots.begin(), slots.end(), [](const Slot& s) { return s.state == StageStatus::pending; });
  if (any_waiting) spdlog::info("running {} with up to {} core(s)", experiment.name, options.jobs);
  ProgressDisplay display(options.terminal, std::chrono::seconds(10));
  int free_threads = options.jobs;
  std::size_t running = 0;
  bool stopping = false;
  auto deadline = Clock::time_point::max();
  auto last_display = Clock::time_point{};

  auto inputs_done = [&](std::size_t i) {
    const auto inputs = plan.input_indices(i);
    return std::all_of(inputs.begin(), inputs.end(),
                       [&](std::size_t k) { return slots[k].state == StageStatus::done; });
  };
  auto skip_dependants = [&](std::size_t failed) {
    std::vector<std::size_t> todo{failed};
    while (!todo.empty()) {
      const std::size_t i = todo.back();
      todo.pop_back();
      for (std::size_t d : plan.dependents(i)) {
        if (slots[d].state != StageStatus::pending) continue;
        slots[d].state = StageStatus::skipped;
        store.mark_status(plan.stage(d).key, StageStatus::skipped,
                          "input " + plan.stage(failed).key.substr(0, 12) + " failed");
        todo.push_back(d);
      }
    }
  };

  while (true) {
    const int signals = g_stop_signals.load();
    if (signals > 0 && !stopping) {
      stopping = true;
      deadline = Clock::now() + std::chrono::seconds(120);
      display.clear();
      spdlog::warn("stopping: asking {} running stage(s) to checkpoint and exit", running);
      for (const auto& s : slots) {
        if (s.state == StageStatus::running) ::kill(s.pid, SIGTERM);
      }
    }
    if (stopping && (signals > 1 || Clock::now() > deadline)) {
      for (const auto& s : slots) {
        if (s.state == StageStatus::running) ::kill(s.pid, SIGKILL);
      }
    }
    bool launched = false;
    for (std::size_t i = 0; i < plan.size() && !stopping; ++i) {
      if (slots[i].state != StageStatus::pending) continue;
      const auto& stage = plan.stage(i);
      const int threads = std::min(stage.threads, options.jobs);
      if (threads > free_threads) continue;
      if (!inputs_done(i)) continue;
      const auto dir = workdir.stage(stage.key);
      write_spec(dir, stage, threads, options.physics_version);
      std::vector<std::string> argv = options.worker_command;
      argv.push_back("--stage");
      argv.push_back(dir.string());
      slots[i].pid = spawn_child(argv, dir / "stage.log", threads);
      slots[i].state = StageStatus::running;
      slots[i].threads = threads;
      slots[i].started = Clock::now();
      free_threads -= threads;
      ++running;
      launched = true;
      store.mark_running(stage.key, slots[i].pid, host_name(), utc_now());
    }
    while (auto exit = reap_child()) {
      const auto it = std::find_if(slots.begin(), slots.end(), [&](const Slot& s) {
        return s.state == StageStatus::running && s.pid == exit->pid;
      });
      if (it == slots.end()) continue;
      const std::size_t i = static_cast<std::size_t>(it - slots.begin());
      const auto& stage = plan.stage(i);
      const auto dir = workdir.stage(stage.key);
      const std::string name = dag::describe_stage(stage, experiment);
      free_threads += it->threads;
      --running;
      display.clear();
      std::optional<Manifest> manifest;
      if (exit->exit_code == 0) manifest = read_manifest(dir);
      if (manifest) {
        // The orchestrator's own measure of the child, which also counts its start-up.
        manifest->worker.cpu_seconds = exit->cpu_seconds;
        manifest->worker.peak_memory_bytes = exit->peak_memory_bytes;
        const std::size_t rows =
            store.ingest(dir, *manifest, experiment, seed_of(stage, experiment));
        if (stage.kind == dag::StageKind::report) copy_figures(dir, *manifest, workdir);
        it->state = StageStatus::done;
        spdlog::info("done: {} in {:.1f} s ({} rows)", name, manifest->worker.wall_seconds, rows);
        continue;
      }
      if (stopping || exit->exit_code == kWorkerInterrupted) {
        it->state = StageStatus::pending;
        store.mark_status(stage.key, StageStatus::pending, "interrupted");
        spdlog::info("stopped: {} (resumes on the next gsx run)", name);
        continue;
      }
      ++it->failures_here;
      const std::string tail = log_tail(dir / "stage.log", 20);
      if (it->failures_here <= options.retries) {
        it->state = StageStatus::pending;
        store.mark_status(stage.key, StageStatus::pending, tail);
        spdlog::warn("failed: {} (exit {}), retrying ({} of {})", name, exit->exit_code,
                     it->failures_here, options.retries);
        continue;
      }
      it->state = StageStatus::failed;
      store.mark_status(stage.key, StageStatus::failed, tail);
      spdlog::error("failed: {} (exit {}); log {}:\n{}", name, exit->exit_code,
                    (dir / "stage.log").string(), tail);
      summary.failures.push_back(
          {name, stage.key, exit->exit_code, (dir / "stage.log").string(), tail});
      skip_dependants(i);
    }
    if (running == 0 && (stopping || !launched)) {
      // Nothing runs: go on only if a stage came back for a retry and can start now.
      const bool launchable =
          !stopping && std::any_of(slots.begin(), slots.end(), [&](const Slot& s) {
            return s.state == StageStatus::pending &&
                   inputs_done(static_cast<std::size_t>(&s - slots.data()));
          });
      if (!launchable) break;
    }
    if (Clock::now() - last_display > std::chrono::milliseconds(500)) {
      last_display = Clock::now();
      RunProgress progress;
      progress.total = plan.size();
      for (std::size_t i = 0; i < plan.size(); ++i) {
        if (slots[i].state == StageStatus::done) ++progress.done;
        if (slots[i].state == StageStatus::failed) ++progress.failed;
        if (slots[i].state == StageStatus::running) {
          progress.running.push_back(read_progress(workdir.stage(plan.stage(i).key),
                                                   dag::describe_stage(plan.stage(i), experiment),
                                                   slots[i].started));
        }
      }
      display.update(progress);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  display.clear();
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);

  for (const auto& s : slots) {
    if (s.state == StageStatus::done) ++summary.done;
    if (s.state == StageStatus::failed) ++summary.failed;
    if (s.state == StageStatus::skipped) ++summary.skipped;
    if (s.state == StageStatus::pending) ++summary.pending;
  }
  summary.interrupted = stopping;
  return summary;
}

}  // namespace gsx::exec

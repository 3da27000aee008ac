#include "exec/orchestrator.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <deque>
#include <fstream>
#include <set>

#include "dag/plan_format.hpp"
#include "exec/snapshot_pruning.hpp"
#include "exec/worker.hpp"
#include "report/run_figures.hpp"
#include "stages/manifest.hpp"
#include "stages/stage_context.hpp"
#include "util/atomic_file.hpp"

namespace gsx::exec {
namespace {

using Clock = std::chrono::steady_clock;
using stages::Manifest;
using store::StageStatus;

const Workdir& with_stage_directory(const Workdir& workdir) {
  std::filesystem::create_directories(workdir.stages());
  return workdir;
}

// The report stage's figures to W/figures/ and its .pvd collections to W/vtk/ (their paths are
// relative to W/vtk/), by every gsx run, so that one deleted comes back. A run of the experiment
// whose report has no .pvd (its VTK output turned off) loses the one W/vtk/ holds, which would
// play an earlier version of the run.
void publish_report_outputs(const std::filesystem::path& stage_dir, const Manifest& manifest,
                            const Workdir& workdir, const experiment::Experiment& experiment) {
  std::set<std::filesystem::path> collections;
  for (const auto& artifact : manifest.artifacts) {
    const auto extension = std::filesystem::path(artifact.path).extension();
    const bool figure = extension == ".svg" || extension == ".png";
    if (!figure && extension != ".pvd") continue;
    const auto to = (figure ? workdir.figures() : workdir.vtk()) /
                    std::filesystem::path(artifact.path).filename();
    if (!figure) collections.insert(to);
    const std::string content = util::read_text_file(stage_dir / artifact.path);
    if (std::filesystem::exists(to) && util::read_text_file(to) == content) continue;
    std::filesystem::create_directories(to.parent_path());
    util::write_file_atomically(to, content);
  }
  for (const auto& run : experiment.runs) {
    const auto stale = workdir.vtk() / (report::file_safe(run.label) + ".pvd");
    if (!collections.contains(stale) && std::filesystem::remove(stale)) {
      spdlog::info("removed {}: run {} has no VTK files in this version", stale.string(),
                   run.label);
    }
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

Orchestrator::Orchestrator(const experiment::Experiment& experiment, const dag::Plan& plan,
                           const Workdir& workdir, std::string physics_version, int retries,
                           const std::vector<std::size_t>& rerun,
                           stages::ArtifactCheck artifact_check)
    : experiment_(experiment),
      plan_(plan),
      workdir_(workdir),
      physics_version_(std::move(physics_version)),
      retries_(retries),
      artifact_check_(artifact_check),
      lock_(with_stage_directory(workdir)),
      store_(store::ResultsStore::open_for_writing(workdir.database())),
      slots_(plan.size()) {
  if (lock_.taken_over_from()) {
    spdlog::warn("took over the lock of {}, which is no longer running", *lock_.taken_over_from());
  }
  const std::int64_t experiment_id = store_.record_experiment(experiment, utc_now());
  const auto run_ids = store_.record_runs(experiment_id, experiment);
  store_.record_plan(plan, run_ids, physics_version_, "stages");
  for (const std::size_t i : rerun) {
    spdlog::info("rerun: {} ({}) from its start", stage_name(i), plan_.stage(i).key.substr(0, 12));
    std::filesystem::remove_all(stage_dir(i));
  }
  reconcile();
}

std::filesystem::path Orchestrator::stage_dir(std::size_t index) const {
  return workdir_.stage(plan_.stage(index).key);
}

std::string Orchestrator::stage_name(std::size_t index) const {
  return dag::describe_stage(plan_.stage(index), experiment_);
}

std::optional<std::int64_t> Orchestrator::seed_of(std::size_t index) const {
  return experiment_.runs[plan_.stage(index).placements.front().run].seed;
}

void Orchestrator::reconcile() {
  const auto records = store_.stage_records();
  std::vector<std::size_t> unreadable;
  for (std::size_t i = 0; i < plan_.size(); ++i) {
    const auto& stage = plan_.stage(i);
    const auto dir = stage_dir(i);
    const auto& record = records.at(stage.key);
    std::optional<Manifest> manifest;
    try {
      manifest = stages::read_manifest(dir);
    } catch (const std::exception& e) {
      spdlog::warn("{}; recomputing the stage", e.what());
    }
    if (manifest) {
      const auto check = stages::check_artifacts(dir, *manifest, artifact_check_);
      const auto& damaged = check.damaged;
      if (damaged.empty()) {
        stages::record_artifact_stamps(dir, check.newly_hashed);
        if (record.status == StageStatus::done && stage.kind == dag::StageKind::report) {
          try {
            publish_report_outputs(dir, *manifest, workdir_, experiment_);
          } catch (const std::exception& e) {
            spdlog::warn("could not copy the report's figures and .pvd files: {}", e.what());
          }
        }
        if (record.status == StageStatus::done || ingest(i, *manifest)) {
          slots_[i].state = StageStatus::done;
        } else {
          unreadable.push_back(i);
        }
        continue;
      }
      spdlog::warn("{} ({}): artifact {} does not match its SHA-256; recomputing", stage_name(i),
                   stage.key.substr(0, 12), damaged.front());
      std::filesystem::remove(dir / stages::kManifestFile);
      ++recomputed_;
    }
    if (record.status != StageStatus::pending) store_.mark_status(stage.key, StageStatus::pending);
  }
  for (const std::size_t i : unreadable) skip_dependants(i);
  for (std::size_t i = 0; i < plan_.size(); ++i) {
    if (plan_.stage(i).kind != dag::StageKind::shear || slots_[i].state != StageStatus::done) {
      continue;
    }
    if (!recompute_if_pruned_and_needed(i)) prune_if_consumed(i);
  }
}

bool Orchestrator::recompute_if_pruned_and_needed(std::size_t shear) {
  const auto dependents = plan_.dependents(shear);
  const auto needing = std::find_if(dependents.begin(), dependents.end(), [&](std::size_t d) {
    return plan_.stage(d).kind == dag::StageKind::analyze && slots_[d].state != StageStatus::done;
  });
  if (needing == dependents.end()) return false;
  const auto dir = stage_dir(shear);
  const auto manifest = stages::read_manifest(dir);
  if (!manifest || !has_pruned_artifacts(*manifest)) return false;
  spdlog::info("{}: its snapshots were pruned and {} needs them; recomputing it", stage_name(shear),
               stage_name(*needing));
  // Kept to check the recomputed segment against (finish()): the later segments were built on it.
  std::filesystem::rename(dir / stages::kManifestFile, dir / kPrunedManifestFile);
  slots_[shear].state = StageStatus::pending;
  store_.mark_status(plan_.stage(shear).key, StageStatus::pending);
  ++recomputed_;
  return true;
}

void Orchestrator::prune_if_consumed(std::size_t shear) {
  if (!experiment_.prune_snapshots || plan_.stage(shear).kind != dag::StageKind::shear ||
      slots_[shear].state != StageStatus::done) {
    return;
  }
  // Every analysis of the segment that any experiment of the workdir recorded (a continued run's
  // source segments have none in its own plan) must be done, and there must be one.
  const auto readers = store_.analysis_readers(plan_.stage(shear).key);
  if (readers.total == 0 || readers.not_done > 0) return;
  try {
    const std::uint64_t freed = prune_snapshots(stage_dir(shear));
    if (freed > 0) {
      spdlog::info("pruned the snapshots of {}: {:.1f} MB", stage_name(shear),
                   1e-6 * static_cast<double>(freed));
    }
  } catch (const std::exception& e) {
    // Pruning only saves space: a manifest that cannot be rewritten leaves the files in place.
    spdlog::warn("could not prune the snapshots of {}: {}", stage_name(shear), e.what());
  }
}

bool Orchestrator::ingest(std::size_t index, const stages::Manifest& manifest) {
  const auto& stage = plan_.stage(index);
  const auto dir = stage_dir(index);
  try {
    const std::size_t rows = store_.ingest(dir, manifest, experiment_, seed_of(index));
    if (stage.kind == dag::StageKind::report) {
      publish_report_outputs(dir, manifest, workdir_, experiment_);
    }
    spdlog::info("done: {} in {:.1f} s ({} rows)", stage_name(index), manifest.worker.wall_seconds,
                 rows);
    return true;
  } catch (const std::exception& e) {
    fail(index, 0,
         fmt::format("its output cannot be ingested ({}); recompute it with gsx run --rerun {}",
                     e.what(), stage.key.substr(0, 12)));
    return false;
  }
}

void Orchestrator::fail(std::size_t index, int exit_code, const std::string& reason) {
  const auto& stage = plan_.stage(index);
  const std::string name = stage_name(index);
  const auto log = stage_dir(index) / "stage.log";
  slots_[index].state = StageStatus::failed;
  store_.mark_status(stage.key, StageStatus::failed, reason);
  spdlog::error("failed: {} ({}{}); log {}:\n{}", name, stage.key.substr(0, 12),
                exit_code != 0 ? fmt::format(", exit {}", exit_code) : "", log.string(), reason);
  failures_.push_back({name, stage.key, exit_code, log.string(), reason});
}

bool Orchestrator::launchable(std::size_t index) const {
  return slots_[index].state == StageStatus::pending && !slots_[index].held;
}

bool Orchestrator::inputs_done(std::size_t index) const {
  const auto inputs = plan_.input_indices(index);
  return std::all_of(inputs.begin(), inputs.end(),
                     [&](std::size_t k) { return slots_[k].state == StageStatus::done; });
}

bool Orchestrator::any_launchable_with_inputs_done() const {
  for (std::size_t i = 0; i < plan_.size(); ++i) {
    if (launchable(i) && inputs_done(i)) return true;
  }
  return false;
}

void Orchestrator::prepare(std::size_t index, int threads) {
  const auto& stage = plan_.stage(index);
  const auto dir = stage_dir(index);
  std::filesystem::create_directories(dir);
  const stages::StageSpec spec{stage.key,    stage.kind, stage.params,
                               stage.inputs, threads,    physics_version_};
  const std::string text = spec.to_json().dump(2) + "\n";
  const auto path = dir / stages::kStageSpecFile;
  if (std::filesystem::exists(path) && util::read_text_file(path) == text) return;
  util::write_file_atomically(path, text);
}

void Orchestrator::mark_started(std::size_t index, std::int64_t id, const std::string& where,
                                bool new_attempt) {
  slots_[index].state = StageStatus::running;
  slots_[index].started = Clock::now();
  if (new_attempt) {
    store_.mark_running(plan_.stage(index).key, id, where, utc_now());
  } else {
    store_.mark_status(plan_.stage(index).key, StageStatus::running);
  }
}

void Orchestrator::skip_dependants(std::size_t failed) {
  std::vector<std::size_t> todo{failed};
  while (!todo.empty()) {
    const std::size_t i = todo.back();
    todo.pop_back();
    for (std::size_t d : plan_.dependents(i)) {
      if (slots_[d].state != StageStatus::pending && slots_[d].state != StageStatus::running) {
        continue;
      }
      slots_[d].state = StageStatus::skipped;
      store_.mark_status(plan_.stage(d).key, StageStatus::skipped,
                         "input " + plan_.stage(failed).key.substr(0, 12) + " failed");
      todo.push_back(d);
    }
  }
}

void Orchestrator::finish(const StageEnd& end, bool stopping) {
  const std::size_t i = end.index;
  Slot& slot = slots_[i];
  if (slot.state != StageStatus::running) return;  // e.g. skipped when an input failed
  const auto& stage = plan_.stage(i);
  const auto dir = stage_dir(i);
  const std::string name = stage_name(i);
  std::optional<Manifest> manifest;
  if (end.kind == StageEnd::Kind::exited && end.exit_code == 0) {
    try {
      manifest = stages::read_manifest(dir);
    } catch (const std::exception& e) {
      fail(i, 0,
           fmt::format("its manifest cannot be read ({}); recompute it with gsx run --rerun {}",
                       e.what(), stage.key.substr(0, 12)));
      skip_dependants(i);
      return;
    }
  }
  if (manifest) {
    if (const auto differs = differs_from_pruned_original(dir, *manifest)) {
      fail(i, 0,
           fmt::format("recomputed to restore its pruned snapshots, it differs from the segment "
                       "its later stages were built on ({}); recompute those with gsx run "
                       "--rerun {}",
                       *differs, stage.key.substr(0, 12)));
      skip_dependants(i);
      return;
    }
    if (end.cpu_seconds) manifest->worker.cpu_seconds = *end.cpu_seconds;
    if (end.peak_memory_bytes) manifest->worker.peak_memory_bytes = *end.peak_memory_bytes;
    if (ingest(i, *manifest)) {
      slot.state = StageStatus::done;
      if (stage.kind == dag::StageKind::analyze) {
        for (std::size_t input : plan_.input_indices(i)) prune_if_consumed(input);
      }
    } else {
      skip_dependants(i);
    }
    return;
  }
  const bool interrupted =
      end.kind == StageEnd::Kind::interrupted ||
      (end.kind == StageEnd::Kind::exited && (stopping || end.exit_code == kWorkerInterrupted));
  if (interrupted || end.kind == StageEnd::Kind::stopped) {
    slot.state = StageStatus::pending;
    slot.held = end.kind == StageEnd::Kind::stopped || stopping;
    const std::string reason = end.reason.empty() ? "interrupted" : end.reason;
    store_.mark_status(stage.key, StageStatus::pending, reason);
    spdlog::info("{}: {} ({})", slot.held ? "stopped" : "interrupted", name,
                 slot.held ? reason + "; resumes on the next gsx run" : reason + "; continuing");
    return;
  }
  ++slot.failures_here;
  const auto log = dir / "stage.log";
  const std::string tail = log_tail(log, 20);
  if (slot.failures_here <= retries_) {
    slot.state = StageStatus::pending;
    store_.mark_status(stage.key, StageStatus::pending, tail);
    spdlog::warn("failed: {} (exit {}), retrying ({} of {})", name, end.exit_code,
                 slot.failures_here, retries_);
    return;
  }
  fail(i, end.exit_code, tail);
  skip_dependants(i);
}

RunProgress Orchestrator::progress() const {
  RunProgress progress;
  progress.total = plan_.size();
  for (std::size_t i = 0; i < plan_.size(); ++i) {
    if (slots_[i].state == StageStatus::done) ++progress.done;
    if (slots_[i].state == StageStatus::failed) ++progress.failed;
    if (slots_[i].state == StageStatus::running) {
      progress.running.push_back(read_progress(stage_dir(i), stage_name(i), slots_[i].started));
    }
  }
  return progress;
}

RunSummary Orchestrator::summary(bool interrupted) const {
  RunSummary summary;
  summary.total = plan_.size();
  for (const auto& s : slots_) {
    if (s.state == StageStatus::done) ++summary.done;
    if (s.state == StageStatus::failed) ++summary.failed;
    if (s.state == StageStatus::skipped) ++summary.skipped;
    if (s.state == StageStatus::pending) ++summary.pending;
    if (s.state == StageStatus::running) ++summary.queued;
  }
  summary.recomputed = recomputed_;
  summary.interrupted = interrupted;
  summary.failures = failures_;
  return summary;
}

}  // namespace gsx::exec

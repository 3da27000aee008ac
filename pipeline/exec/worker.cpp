#include "exec/worker.hpp"

#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <nlohmann/json.hpp>
#include <optional>

#include "exec/child_process.hpp"
#include "exec/owner_lock.hpp"
#include "exec/workdir.hpp"
#include "stages/artifact_check.hpp"
#include "util/atomic_file.hpp"

namespace gsx::exec {
namespace {

using stages::Manifest;
using stages::write_manifest;

std::atomic<bool> g_stop_requested{false};

extern "C" void request_stop(int) {
  g_stop_requested.store(true);
}

stages::StageSpec read_spec(const std::filesystem::path& stage_dir) {
  return stages::StageSpec::from_json(
      nlohmann::json::parse(util::read_text_file(stage_dir / stages::kStageSpecFile)));
}

double seconds(const timeval& t) {
  return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
}

}  // namespace

int run_worker(const std::filesystem::path& stage_dir, const stages::StageKindRegistry& kinds,
               const std::string& physics_version, const std::string& command_line) {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // Started with them blocked (spawn_child): a stop asked for during start-up reaches the
  // handlers from here.
  const sigset_t stop = stop_signals();
  sigprocmask(SIG_UNBLOCK, &stop, nullptr);

  // One process per stage directory, even if two orchestrators were ever pointed at it.
  std::optional<OwnerLock> lock;
  try {
    lock.emplace(stage_dir / ".worker.lock");
  } catch (const std::runtime_error& error) {
    spdlog::error("stage {} cannot be run here: {}", stage_dir.string(), error.what());
    return kWorkerFailed;
  }
  const auto wall_start = std::chrono::steady_clock::now();
  const std::string started_at = utc_now();
  try {
    const stages::StageSpec spec = read_spec(stage_dir);
    if (spec.physics_version != physics_version) {
      throw std::runtime_error(
          "this stage was planned for physics version " + spec.physics_version + ", this gsx is " +
          physics_version +
          ": another build or a CPU with another floating-point fingerprint would not give the "
          "same bits; run the same gsx build on nodes of one kind (docs/cluster.md, \"Mixing "
          "builds\"), or plan again with this one (gsx run)");
    }
    const stages::StageFunction* kind = kinds.find(spec.kind);
    if (kind == nullptr) {
      throw std::runtime_error("no function registered for stage kind " +
                               std::string(dag::kind_name(spec.kind)));
    }
    std::vector<stages::StageInput> inputs;
    for (const auto& key : spec.inputs) {
      const auto dir = stage_dir.parent_path() / key;
      inputs.push_back({read_spec(dir), dir});
    }
    spdlog::info("stage {} ({}) starting with {} thread(s)", spec.key.substr(0, 12),
                 dag::kind_name(spec.kind), spec.threads);
    stages::StageContext context(stage_dir, spec, std::move(inputs), g_stop_requested);
    (*kind)(context);

    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    Manifest manifest;
    manifest.stage_key = spec.key;
    manifest.kind = std::string(dag::kind_name(spec.kind));
    manifest.artifacts = context.artifacts();
    manifest.tables = context.tables();
    stages::WorkerReport& worker = manifest.worker;
    worker.host = host_name();
    worker.threads = spec.threads;
    worker.command_line = command_line;
    worker.started_at = started_at;
    worker.finished_at = utc_now();
    worker.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    worker.cpu_seconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
    worker.peak_memory_bytes = static_cast<std::int64_t>(usage.ru_maxrss) * 1024;
    // Stamps first: the manifest marks the stage done (stages/artifact_check.hpp).
    stages::record_artifact_stamps(stage_dir, stages::stamps_of_written(stage_dir, manifest));
    write_manifest(stage_dir, manifest);
    spdlog::info("stage {} done in {:.1f} s", spec.key.substr(0, 12), worker.wall_seconds);
    return kWorkerDone;
  } catch (const stages::StageInterrupted& e) {
    spdlog::warn("{}", e.what());
    return kWorkerInterrupted;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kWorkerFailed;
  }
}

}  // namespace gsx::exec

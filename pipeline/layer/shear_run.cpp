#include "layer/shear_run.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "layer/snapshot_file.hpp"
#include "layer/time_series.hpp"
#include "util/atomic_file.hpp"

namespace gsx::layer {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr std::uint64_t kStepsPerChunk = 2000;  // stop requests are honoured between chunks
constexpr const char* kResumeFile = "resume.json";

bool is_resume_checkpoint(const fs::path& file) {
  return file.filename().string().rfind("resume_", 0) == 0;
}

// What a resume point records beside its checkpoint.
struct Progress {
  std::uint64_t steps_done = 0;
  std::uint64_t steps = 0;
  std::size_t first_snapshot = 0;
  std::size_t snapshots = 0;
  double time_origin = 0;
  std::uint64_t last_snapshot_step = 0;  // a regular and a slip snapshot may fall on one step
  SlipTrigger::State trigger;
};

json trigger_to_json(const SlipTrigger::State& t) {
  return {{"started", t.started},
          {"in_slip", t.in_slip},
          {"extreme", t.extreme},
          {"samples_in_slip", t.samples_in_slip}};
}

SlipTrigger::State trigger_from_json(const json& j) {
  return {j.at("started").get<bool>(), j.at("in_slip").get<bool>(), j.at("extreme").get<double>(),
          j.at("samples_in_slip").get<std::uint64_t>()};
}

std::optional<ShearStart> resume(const fs::path& dir, const ShearRunControl& control,
                                 Progress& progress) {
  const fs::path resume_path = dir / kResumeFile;
  // A crash after the time series was handed on but before the caller finished leaves a resume
  // point without its rows: the run starts again.
  if (fs::exists(resume_path) && !fs::exists(dir / "time_series.tsv")) fs::remove(resume_path);
  if (!fs::exists(resume_path)) return std::nullopt;
  const json r = json::parse(util::read_text_file(resume_path));
  progress.steps_done = r["steps_done"].get<std::uint64_t>();
  progress.steps = r["steps"].get<std::uint64_t>();
  progress.first_snapshot = r["first_snapshot"].get<std::size_t>();
  progress.snapshots = r["snapshots"].get<std::size_t>();
  progress.time_origin = r["time_origin"].get<double>();
  progress.last_snapshot_step = r["last_snapshot_step"].get<std::uint64_t>();
  progress.trigger = trigger_from_json(r["slip_trigger"]);
  ShearStart state{
      dem::ShearedLayer::load(dir / r["checkpoint"].get<std::string>(), control.threads),
      progress.steps, progress.first_snapshot, progress.time_origin};
  fs::resize_file(dir / "time_series.tsv", r["rows_bytes"].get<std::uintmax_t>());
  const std::string first_stale = snapshot_name(progress.first_snapshot + progress.snapshots);
  for (const auto& entry : fs::directory_iterator(dir / "snapshots")) {
    if (entry.path().filename().string() >= first_stale) fs::remove(entry.path());
  }
  return state;
}

}  // namespace

bool SlipTrigger::update(double mu) {
  if (!started_) {
    started_ = true;
    extreme_ = mu;
    return false;
  }
  if (!in_slip_) {
    extreme_ = std::max(extreme_, mu);
    if (mu >= extreme_ - drop_) return false;
    in_slip_ = true;
    extreme_ = mu;
    samples_in_slip_ = 0;
    return true;
  }
  extreme_ = std::min(extreme_, mu);
  ++samples_in_slip_;
  if (mu > extreme_ + drop_) {
    in_slip_ = false;
    extreme_ = mu;
    return false;
  }
  return samples_in_slip_ % every_ == 0;
}

void SlipTrigger::restore(const State& s) {
  started_ = s.started;
  in_slip_ = s.in_slip;
  extreme_ = s.extreme;
  samples_in_slip_ = s.samples_in_slip;
}

ShearRunResult run_shear(const fs::path& dir, const std::function<ShearStart()>& start,
                         const ShearRunControl& control, const SlipSampling& sampling) {
  const fs::path rows_path = dir / "time_series.tsv";
  const fs::path snapshots_dir = dir / "snapshots";
  fs::create_directories(snapshots_dir);

  Progress progress;
  std::optional<ShearStart> state = resume(dir, control, progress);
  const bool resumed = state.has_value();
  if (resumed) {
    spdlog::info("resuming the shear at step {} of {}", progress.steps_done, progress.steps);
  } else {
    state.emplace(start());
    progress.steps = state->steps;
    progress.first_snapshot = state->first_snapshot;
    progress.time_origin = state->time_origin;
    for (const auto& entry : fs::directory_iterator(snapshots_dir)) fs::remove(entry.path());
    fs::remove(rows_path);
  }
  const std::uint64_t resumed_at = progress.steps_done;
  dem::ShearedLayer& layer = state->layer;

  TimeSeriesWriter rows(rows_path);
  auto write_snapshot = [&](const dem::LayerSnapshot& s) {
    if (progress.snapshots > 0 && s.step == progress.last_snapshot_step) return;
    util::write_file_atomically(
        snapshots_dir / snapshot_name(progress.first_snapshot + progress.snapshots),
        format_snapshot(s));
    ++progress.snapshots;
    progress.last_snapshot_step = s.step;
  };
  const double sample_interval = layer.shear_params().sample_interval;
  const bool slip_snapshots = sampling.interval > 0 && sample_interval > 0;
  SlipTrigger trigger(
      sampling.trigger_drop,
      slip_snapshots
          ? std::max<std::uint64_t>(
                1, static_cast<std::uint64_t>(std::llround(sampling.interval / sample_interval)))
          : 1);
  trigger.restore(progress.trigger);
  dem::LayerCallbacks callbacks;
  callbacks.on_sample = [&](const dem::LayerSample& s) {
    rows.write(s, progress.time_origin);
    if (slip_snapshots && trigger.update(s.mu)) write_snapshot(layer.snapshot());
  };
  callbacks.on_snapshot = write_snapshot;
  callbacks.on_regime_change = [](const dem::RegimeChange& change) {
    if (change.quasi_static) {
      spdlog::info("back in the quasi-static regime at t = {} s (I = {:.2e})", change.time,
                   change.inertial_number);
    } else {
      spdlog::warn("left the quasi-static regime at t = {} s: inertial number {:.2e} > {:g}",
                   change.time, change.inertial_number, dem::kQuasiStaticLimit);
    }
  };

  auto save_resume_point = [&] {
    rows.sync();
    const std::string name = fmt::format("resume_{}.ckpt", progress.steps_done);
    layer.save(dir / name);
    util::fsync_directory(dir);
    const json r{{"steps_done", progress.steps_done},
                 {"steps", progress.steps},
                 {"first_snapshot", progress.first_snapshot},
                 {"snapshots", progress.snapshots},
                 {"time_origin", progress.time_origin},
                 {"last_snapshot_step", progress.last_snapshot_step},
                 {"slip_trigger", trigger_to_json(trigger.state())},
                 {"rows_bytes", rows.bytes()},
                 {"checkpoint", name}};
    util::write_file_atomically(dir / kResumeFile, r.dump(2) + "\n");
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (is_resume_checkpoint(entry.path()) && entry.path().filename() != name) {
        fs::remove(entry.path());
      }
    }
  };

  const auto started = Clock::now();
  auto last_checkpoint = started;
  std::uint64_t last_checkpoint_step = progress.steps_done;
  while (progress.steps_done < progress.steps) {
    const std::uint64_t steps = std::min(kStepsPerChunk, progress.steps - progress.steps_done);
    layer.advance(steps, callbacks);
    progress.steps_done += steps;
    if (control.progress) {
      control.progress(static_cast<double>(progress.steps_done) /
                       static_cast<double>(progress.steps));
    }
    if (control.stop_requested && control.stop_requested()) {
      save_resume_point();
      throw ShearRunStopped();
    }
    const bool steps_due =
        control.checkpoint_every_steps > 0 &&
        progress.steps_done - last_checkpoint_step >= control.checkpoint_every_steps;
    if (progress.steps_done < progress.steps &&
        (steps_due || Clock::now() - last_checkpoint > control.checkpoint_every)) {
      save_resume_point();
      last_checkpoint = Clock::now();
      last_checkpoint_step = progress.steps_done;
    }
  }
  rows.sync();
  const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
  const double max_inertial_number = layer.max_inertial_number();
  return {std::move(layer),
          progress.steps,
          resumed_at,
          resumed,
          progress.first_snapshot,
          progress.snapshots,
          progress.time_origin,
          max_inertial_number,
          seconds};
}

void remove_resume_point(const fs::path& dir) {
  fs::remove(dir / kResumeFile);
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (is_resume_checkpoint(entry.path())) fs::remove(entry.path());
  }
}

}  // namespace gsx::layer

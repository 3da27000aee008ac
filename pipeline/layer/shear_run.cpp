#include "layer/shear_run.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <gsx/dem/checkpoint_bytes.hpp>
#include <gsx/dem/world.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "layer/slip_recorder.hpp"
#include "layer/snapshot_file.hpp"
#include "layer/time_series.hpp"
#include "util/atomic_file.hpp"
#include "util/sha256.hpp"

namespace gsx::layer {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr std::uint64_t kStepsPerChunk = 2000;  // stop requests are honoured between chunks
// The newest resume point and the one before it, kept in case the newest is found damaged.
constexpr const char* kResumeFile = "resume.json";
constexpr const char* kPreviousResumeFile = "resume.previous.json";

// A checkpoint or slip queue of a resume point (resume_<n>.ckpt, resume_<n>.ckpt.queue).
bool is_resume_checkpoint(const fs::path& file) {
  return file.filename().string().rfind("resume_", 0) == 0;
}

// What a resume point records beside its checkpoint.
struct Progress {
  std::uint64_t steps = 0;
  std::uint64_t steps_done = 0;
  std::size_t first_snapshot = 0;
  std::size_t snapshots = 0;
  double time_origin = 0;
  SlipDetectorState slip_detector;           // the recorder's, and
  SlipRecorder::Strides slip_strides;        // its strides and
  std::deque<QueuedSnapshot> slip_queue;     // its queued snapshots
  std::vector<std::string> snapshot_sha256;  // of the snapshots written, in order
};

// SHA-256 of the first `bytes` of a file ("" when it is shorter).
std::string prefix_sha256(const fs::path& file, std::uintmax_t bytes) {
  const std::string text = util::read_text_file(file);
  return text.size() < bytes ? std::string()
                             : util::sha256_hex(std::string_view(text).substr(0, bytes));
}

// Why the files of a resume point no longer match it (edited, truncated, lost), or "" when they
// do: such a resume point is dropped and the run starts again, never continued from wrong data.
std::string damage(const fs::path& dir, const json& r) {
  if (!r.contains("rows_sha256") || !r.contains("snapshot_sha256")) {
    return "it predates checksums";
  }
  const auto rows_bytes = r.at("rows_bytes").get<std::uintmax_t>();
  if (prefix_sha256(dir / "time_series.tsv", rows_bytes) !=
      r.at("rows_sha256").get<std::string>()) {
    return "time_series.tsv differs from what it recorded";
  }
  const auto first = r.at("first_snapshot").get<std::size_t>();
  const auto& hashes = r.at("snapshot_sha256");
  for (std::size_t k = 0; k < hashes.size(); ++k) {
    const fs::path file = dir / "snapshots" / snapshot_name(first + k);
    if (!fs::exists(file) || util::sha256_file(file) != hashes[k].get<std::string>()) {
      return "snapshots/" + file.filename().string() + " differs from what it recorded";
    }
  }
  const json& slips = r.at("slip_recorder");
  const fs::path queue = dir / slips.at("queue_file").get<std::string>();
  if (!fs::exists(queue) ||
      util::sha256_file(queue) != slips.at("queue_sha256").get<std::string>()) {
    return queue.filename().string() + " differs from what it recorded";
  }
  return "";
}

class QueueDamaged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The slip recorder's queue beside a checkpoint: the snapshots' texts one after the other in
// `<checkpoint>.queue`, their steps and lengths in resume.json.
json save_queue(const std::deque<QueuedSnapshot>& queue, const fs::path& file) {
  std::string texts;
  json index = json::array();
  for (const QueuedSnapshot& q : queue) {
    const std::string text = q.text();
    index.push_back({{"step", q.step}, {"regular", q.regular}, {"bytes", text.size()}});
    texts += text;
  }
  util::write_file_atomically(file, texts);
  return index;
}

std::deque<QueuedSnapshot> load_queue(const json& index, const fs::path& file) {
  const std::string texts = util::read_text_file(file);
  std::deque<QueuedSnapshot> queue;
  std::size_t offset = 0;
  for (const json& q : index) {
    const auto bytes = q.at("bytes").get<std::size_t>();
    if (offset + bytes > texts.size()) {
      throw QueueDamaged(file.string() + ": shorter than its resume point says");
    }
    queue.push_back({q.at("step").get<std::uint64_t>(), q.at("regular").get<bool>(),
                     texts.substr(offset, bytes)});
    offset += bytes;
  }
  return queue;
}

// The resume point recorded in `record_file`, or the reason it cannot be used.
struct ResumePoint {
  json record;
  Progress progress;
  std::optional<dem::ShearedLayer> layer;
  std::string problem;  // "" when usable
};

// Everything a resume point records, read with at(): a field missing or of the wrong type is
// damage (a json::exception), like a checksum that does not match.
Progress progress_of(const json& r, const fs::path& dir) {
  Progress p;
  p.steps_done = r.at("steps_done").get<std::uint64_t>();
  p.steps = r.at("steps").get<std::uint64_t>();
  p.first_snapshot = r.at("first_snapshot").get<std::size_t>();
  p.snapshots = r.at("snapshots").get<std::size_t>();
  p.time_origin = r.at("time_origin").get<double>();
  const json& slips = r.at("slip_recorder");
  p.slip_detector = slip_detector_from_json(slips.at("detector"));
  const json& strides = slips.at("strides");
  p.slip_strides = {strides.at("slip").get<std::uint64_t>(),
                    strides.at("tail").get<std::uint64_t>()};
  p.slip_queue = load_queue(slips.at("queue"), dir / slips.at("queue_file").get<std::string>());
  p.snapshot_sha256 = r.at("snapshot_sha256").get<std::vector<std::string>>();
  return p;
}

ResumePoint read_resume_point(const fs::path& dir, const fs::path& record_file, int threads) {
  ResumePoint point;
  try {
    point.record = json::parse(util::read_text_file(record_file));
    point.problem = damage(dir, point.record);
    if (point.problem.empty()) {
      point.progress = progress_of(point.record, dir);
      point.layer.emplace(
          dem::ShearedLayer::load(dir / point.record.at("checkpoint").get<std::string>(), threads));
    }
  } catch (const json::exception& e) {
    point.problem = record_file.filename().string() + " is damaged (" + e.what() + ")";
  } catch (const dem::CheckpointError& e) {
    point.problem = e.what();
  } catch (const QueueDamaged& e) {
    point.problem = e.what();
  }
  return point;
}

// The newest usable resume point, falling back to the one before it when the newest is damaged;
// every fallback is logged. `resumed_from` gets the record used.
std::optional<ShearStart> resume(const fs::path& dir, const ShearRunControl& control,
                                 Progress& progress, json& resumed_from) {
  // A crash after the time series was handed on but before the caller finished leaves resume
  // points without their rows: the run starts again.
  if (!fs::exists(dir / "time_series.tsv")) {
    fs::remove(dir / kResumeFile);
    fs::remove(dir / kPreviousResumeFile);
  }
  std::optional<ResumePoint> usable;
  for (const char* record_file : {kResumeFile, kPreviousResumeFile}) {
    if (!fs::exists(dir / record_file)) continue;
    ResumePoint point = read_resume_point(dir, dir / record_file, control.threads);
    if (point.problem.empty()) {
      usable.emplace(std::move(point));
      break;
    }
    spdlog::warn("the resume point {} in {} is not usable ({}): {}", record_file, dir.string(),
                 point.problem,
                 record_file == std::string(kResumeFile) && fs::exists(dir / kPreviousResumeFile)
                     ? "trying the one before it"
                     : "the run starts again");
  }
  if (!usable) {
    remove_resume_point(dir);
    return std::nullopt;
  }
  const json& r = usable->record;
  progress = std::move(usable->progress);
  ShearStart state{std::move(*usable->layer), progress.steps, progress.first_snapshot,
                   progress.time_origin, progress.slip_detector};
  fs::resize_file(dir / "time_series.tsv", r.at("rows_bytes").get<std::uintmax_t>());
  const std::string first_stale = snapshot_name(progress.first_snapshot + progress.snapshots);
  for (const auto& entry : fs::directory_iterator(dir / "snapshots")) {
    if (entry.path().filename().string() >= first_stale) fs::remove(entry.path());
  }
  resumed_from = r;
  return state;
}

}  // namespace

ShearRunResult run_shear(const fs::path& dir, const std::function<ShearStart()>& start,
                         const ShearRunControl& control, const SlipSampling& sampling) {
  const fs::path rows_path = dir / "time_series.tsv";
  const fs::path snapshots_dir = dir / "snapshots";
  fs::create_directories(snapshots_dir);

  Progress progress;
  json newest_record;  // the resume point this run resumed from or saved last
  std::optional<ShearStart> state = resume(dir, control, progress, newest_record);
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
  std::uint64_t last_written_step = 0;
  auto write_snapshot = [&](std::uint64_t step, const std::string& text) {
    if (progress.snapshots > 0 && step <= last_written_step) {
      throw std::logic_error(
          fmt::format("snapshot of step {} after one of step {}", step, last_written_step));
    }
    util::write_file_atomically(
        snapshots_dir / snapshot_name(progress.first_snapshot + progress.snapshots), text);
    progress.snapshot_sha256.push_back(util::sha256_hex(text));
    ++progress.snapshots;
    last_written_step = step;
  };
  const dem::ShearParams& shear = layer.shear_params();
  SlipRecorderParams recording;
  if (sampling.interval > 0 && shear.sample_interval > 0) {
    recording.state_every = std::max<std::uint64_t>(1, layer.steps_for(sampling.interval));
    recording.margin = layer.steps_for(std::max(sampling.margin, shear.sample_interval));
  }
  recording.drop = sampling.trigger_drop;
  recording.per_slip = sampling.per_slip;
  const std::uint64_t origin = layer.shear_start_step();
  SlipRecorder recorder(recording, origin, write_snapshot);
  if (resumed) {
    recorder.restore(state->slip_detector, progress.slip_strides, std::move(progress.slip_queue));
  } else {
    recorder.restore(state->slip_detector, {}, {});
  }

  dem::LayerCallbacks callbacks;
  callbacks.on_sample = [&](const dem::LayerSample& s) {
    rows.write(s, progress.time_origin);
    recorder.on_sample(s.step, s.mu);
  };
  callbacks.on_snapshot = [&](const dem::LayerSnapshot& s) { recorder.on_regular_snapshot(s); };
  callbacks.on_regime_change = [](const dem::RegimeChange& change) {
    if (change.quasi_static) {
      spdlog::info("back in the quasi-static regime at t = {} s (I = {:.2e})", change.time,
                   change.inertial_number);
    } else {
      spdlog::warn("left the quasi-static regime at t = {} s: inertial number {:.2e} > {:g}",
                   change.time, change.inertial_number, dem::kQuasiStaticLimit);
    }
  };
  // Advances `steps`, offering the recorder a state at every multiple of state_every.
  auto advance = [&](std::uint64_t steps) {
    const std::uint64_t every = recording.state_every;
    while (steps > 0) {
      const std::uint64_t since = layer.world().step_count() - origin;
      const std::uint64_t n = every > 0 ? std::min(steps, every - since % every) : steps;
      layer.advance(n, callbacks);
      steps -= n;
      if (every > 0 && (layer.world().step_count() - origin) % every == 0) {
        recorder.on_state(layer.snapshot());
      }
    }
  };

  auto save_resume_point = [&] {
    rows.sync();
    const std::string name = fmt::format("resume_{}.ckpt", progress.steps_done);
    const std::string queue_name = name + ".queue";
    layer.save(dir / name);
    const json queue = save_queue(recorder.queue(), dir / queue_name);
    util::fsync_directory(dir);
    const std::uintmax_t rows_bytes = rows.bytes();
    const json r{
        {"steps_done", progress.steps_done},
        {"steps", progress.steps},
        {"first_snapshot", progress.first_snapshot},
        {"snapshots", progress.snapshots},
        {"time_origin", progress.time_origin},
        {"slip_recorder",
         {{"detector", to_json(recorder.detector())},
          {"strides", {{"slip", recorder.strides().slip}, {"tail", recorder.strides().tail}}},
          {"queue", queue},
          {"queue_file", queue_name},
          {"queue_sha256", util::sha256_file(dir / queue_name)}}},
        {"rows_bytes", rows_bytes},
        {"rows_sha256", prefix_sha256(rows_path, rows_bytes)},
        {"snapshot_sha256", progress.snapshot_sha256},
        {"checkpoint", name}};
    // The new point first: a crash between the two writes leaves it and the one before the
    // previous, both with their files (nothing is removed before both are written).
    util::write_file_atomically(dir / kResumeFile, r.dump(2) + "\n");
    if (!newest_record.is_null()) {
      util::write_file_atomically(dir / kPreviousResumeFile, newest_record.dump(2) + "\n");
    }
    util::fsync_directory(dir);
    std::set<std::string> kept{name, queue_name};
    if (!newest_record.is_null()) {
      kept.insert(newest_record["checkpoint"].get<std::string>());
      kept.insert(newest_record["slip_recorder"]["queue_file"].get<std::string>());
    }
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string file = entry.path().filename().string();
      if (is_resume_checkpoint(entry.path()) && !kept.contains(file)) fs::remove(entry.path());
    }
    newest_record = r;
  };

  const auto started = Clock::now();
  auto last_checkpoint = started;
  std::uint64_t last_checkpoint_step = progress.steps_done;
  while (progress.steps_done < progress.steps) {
    const std::uint64_t steps = std::min(kStepsPerChunk, progress.steps - progress.steps_done);
    advance(steps);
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
  recorder.flush();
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
          recorder.detector(),
          max_inertial_number,
          seconds};
}

void remove_resume_point(const fs::path& dir) {
  fs::remove(dir / kResumeFile);
  fs::remove(dir / kPreviousResumeFile);
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (is_resume_checkpoint(entry.path())) fs::remove(entry.path());
  }
}

}  // namespace gsx::layer

// shear: one segment of the shear run. Segment 0 starts shearing the consolidated layer; segment
// k > 0 continues from segment k-1's final state. Inside a segment the stage checkpoints to work/
// every minute and when asked to stop, together with the time-series bytes and snapshots written
// so far; a rerun continues from the newest checkpoint, and the engine's bit-identical restart
// makes the finished segment the same as an uninterrupted one.
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <gsx/dem/layer.hpp>
#include <nlohmann/json.hpp>

#include "stages/engine_stages.hpp"
#include "stages/layer_parameters.hpp"
#include "stages/snapshot_file.hpp"
#include "stages/time_series_rows.hpp"
#include "util/atomic_file.hpp"

namespace gsx::stages {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr std::uint64_t kStepsPerChunk = 2000;  // stop requests are honoured between chunks
constexpr auto kCheckpointEvery = std::chrono::seconds(60);

std::string snapshot_name(std::size_t index) {
  return fmt::format("snapshot_{:06}.tsv", index);
}

// Appends rows to a file and makes them durable on request.
class RowFile {
 public:
  explicit RowFile(const std::filesystem::path& path) : file_(std::fopen(path.c_str(), "ab")) {
    if (file_ == nullptr) throw std::runtime_error("cannot open " + path.string());
  }
  RowFile(const RowFile&) = delete;
  RowFile& operator=(const RowFile&) = delete;
  ~RowFile() {
    if (file_) std::fclose(file_);
  }
  void append(const std::string& text) {
    if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) {
      throw std::runtime_error("cannot write time series rows");
    }
  }
  void sync() {
    if (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0) {
      throw std::runtime_error("cannot sync time series rows");
    }
  }
  void close() {
    sync();
    std::fclose(file_);
    file_ = nullptr;
  }

 private:
  std::FILE* file_;
};

struct SegmentState {
  std::uint64_t steps_done = 0;
  std::size_t first_snapshot = 0;
  std::size_t snapshots = 0;
  double shear_start_time = 0.0;
};

}  // namespace

void run_shear_stage(StageContext& context) {
  const json& p = context.params();
  const std::size_t segment = p["segment"].get<std::size_t>();
  const auto& input = context.inputs().at(0);
  const auto work = context.work_directory();
  const auto rows_path = work / "time_series.tsv";
  const auto snapshots_dir = work / "snapshots";
  const auto resume_path = work / "resume.json";
  std::filesystem::create_directories(snapshots_dir);

  SegmentState state;
  std::optional<dem::ShearedLayer> layer;
  // A crash after the time series was published but before the manifest leaves a checkpoint
  // without its rows: start the segment again then.
  if (std::filesystem::exists(resume_path) && !std::filesystem::exists(rows_path)) {
    std::filesystem::remove(resume_path);
  }
  if (std::filesystem::exists(resume_path)) {
    const json resume = json::parse(util::read_text_file(resume_path));
    state.steps_done = resume["steps_done"].get<std::uint64_t>();
    state.first_snapshot = resume["first_snapshot"].get<std::size_t>();
    state.snapshots = resume["snapshots"].get<std::size_t>();
    state.shear_start_time = resume["shear_start_time"].get<double>();
    layer.emplace(
        dem::ShearedLayer::load(work / resume["checkpoint"].get<std::string>(), context.threads()));
    std::filesystem::resize_file(rows_path, resume["rows_bytes"].get<std::uintmax_t>());
    for (const auto& entry : std::filesystem::directory_iterator(snapshots_dir)) {
      if (entry.path().filename() >= snapshot_name(state.first_snapshot + state.snapshots)) {
        std::filesystem::remove(entry.path());
      }
    }
    spdlog::info("resuming segment {} at step {} of its checkpoint", segment, state.steps_done);
  } else {
    layer.emplace(dem::ShearedLayer::load(input.directory / "layer.ckpt", context.threads()));
    if (segment == 0) {
      layer->start_shear(shear_params(p));
      state.shear_start_time = layer->sample().time;
    } else {
      const json previous = json::parse(util::read_text_file(input.directory / "segment.json"));
      state.first_snapshot = previous["first_snapshot"].get<std::size_t>() +
                             previous["snapshot_count"].get<std::size_t>();
      state.shear_start_time = previous["shear_start_time"].get<double>();
    }
    for (const auto& entry : std::filesystem::directory_iterator(snapshots_dir)) {
      std::filesystem::remove(entry.path());
    }
    util::write_file_atomically(rows_path, time_series_header());
  }

  const double duration = p["segment_displacement"].get<double>() / p["velocity"].get<double>();
  const std::uint64_t total_steps = layer->steps_for(duration);
  RowFile rows(rows_path);
  dem::LayerCallbacks callbacks;
  callbacks.on_sample = [&](const dem::LayerSample& s) {
    rows.append(time_series_row(s, state.shear_start_time));
  };
  callbacks.on_snapshot = [&](const dem::LayerSnapshot& s) {
    util::write_file_atomically(
        snapshots_dir / snapshot_name(state.first_snapshot + state.snapshots), format_snapshot(s));
    ++state.snapshots;
  };
  callbacks.on_regime_change = [](const dem::RegimeChange& change) {
    if (change.quasi_static) {
      spdlog::info("back in the quasi-static regime at t = {} s (I = {:.2e})", change.time,
                   change.inertial_number);
    } else {
      spdlog::warn("left the quasi-static regime at t = {} s: inertial number {:.2e} > 1e-3",
                   change.time, change.inertial_number);
    }
  };

  auto save_checkpoint = [&] {
    rows.sync();
    const std::string name = fmt::format("resume_{}.ckpt", state.steps_done);
    layer->save(work / name);
    util::fsync_directory(work);
    const json resume{{"steps_done", state.steps_done},
                      {"first_snapshot", state.first_snapshot},
                      {"snapshots", state.snapshots},
                      {"shear_start_time", state.shear_start_time},
                      {"rows_bytes", std::filesystem::file_size(rows_path)},
                      {"checkpoint", name}};
    util::write_file_atomically(resume_path, resume.dump(2) + "\n");
    for (const auto& entry : std::filesystem::directory_iterator(work)) {
      const std::string file = entry.path().filename().string();
      if (file.rfind("resume_", 0) == 0 && file != name) std::filesystem::remove(entry.path());
    }
  };

  auto last_checkpoint = Clock::now();
  while (state.steps_done < total_steps) {
    const std::uint64_t steps = std::min(kStepsPerChunk, total_steps - state.steps_done);
    layer->advance(steps, callbacks);
    state.steps_done += steps;
    context.report_progress(
        static_cast<double>(state.steps_done) / static_cast<double>(total_steps),
        fmt::format("segment {}", segment));
    if (context.stop_requested()) {
      save_checkpoint();
      throw StageInterrupted();
    }
    if (Clock::now() - last_checkpoint > kCheckpointEvery) {
      save_checkpoint();
      last_checkpoint = Clock::now();
    }
  }

  rows.close();
  const auto final_checkpoint = work / "layer.ckpt";
  layer->save(final_checkpoint);
  context.publish_artifact(final_checkpoint, "layer.ckpt");
  context.publish_artifact(rows_path, "time_series.tsv");
  context.add_table("time_series", "time_series.tsv");
  json names = json::array();
  for (std::size_t k = 0; k < state.snapshots; ++k) {
    const std::string name = snapshot_name(state.first_snapshot + k);
    context.publish_artifact(snapshots_dir / name, "snapshots/" + name);
    names.push_back("snapshots/" + name);
  }
  const json summary{{"segment", segment},
                     {"first_snapshot", state.first_snapshot},
                     {"snapshot_count", state.snapshots},
                     {"shear_start_time", state.shear_start_time},
                     {"steps", total_steps},
                     {"snapshots", names}};
  context.write_artifact("segment.json", summary.dump(2) + "\n");
  std::filesystem::remove_all(work);
  spdlog::info("segment {}: {} steps, {} snapshot(s)", segment, total_steps, state.snapshots);
}

}  // namespace gsx::stages

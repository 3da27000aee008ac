// shear: one segment of the shear run (layer/shear_run.hpp, in the stage's work/ directory).
// Segment 0 starts shearing the consolidated layer; segment k > 0 continues from segment k-1's
// final state (its layer and where its slip detection stopped), under its own drive and outputs:
// the same as segment k-1's, except at the first segment of a continued run
// (experiment/continuation.hpp), which changes them and may carry a new top plate mass and a
// perturbation of the gouge. The driver
// saves a resume point every minute and when asked to stop; a rerun continues from it, and the
// engine's bit-identical restart makes the finished segment the same as an uninterrupted one.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <gsx/dem/layer.hpp>
#include <nlohmann/json.hpp>

#include "layer/layer_config.hpp"
#include "layer/shear_run.hpp"
#include "layer/snapshot_file.hpp"
#include "stages/engine_stages.hpp"
#include "util/atomic_file.hpp"

namespace gsx::stages {

using nlohmann::json;

void run_shear_stage(StageContext& context) {
  const json& p = context.params();
  const std::size_t segment = p.at("segment").get<std::size_t>();
  const auto& input = context.inputs().at(0);
  const auto work = context.work_directory();

  auto start = [&] {
    dem::ShearedLayer layer =
        dem::ShearedLayer::load(input.directory / "layer.ckpt", context.threads());
    std::size_t first_snapshot = 0;
    double time_origin = 0;
    layer::SlipDetectorState slip_detector;
    if (segment == 0) {
      layer.start_shear(layer::shear(p));
      time_origin = layer.sample().time;
    } else {
      const json previous = json::parse(util::read_text_file(input.directory / "segment.json"));
      first_snapshot = previous.at("first_snapshot").get<std::size_t>() +
                       previous.at("snapshot_count").get<std::size_t>();
      time_origin = previous.at("shear_start_time").get<double>();
      slip_detector = layer::slip_detector_from_json(previous.at("slip_detector"));
      std::optional<double> plate_mass;
      if (p.contains("plates")) plate_mass = p.at("plates").at("mass").get<double>();
      layer.change_shear(layer::shear(p), plate_mass);
      if (p.contains("perturbation")) {
        layer.perturb_gouge(p.at("perturbation").at("amplitude").get<double>(),
                            p.at("perturbation").at("seed").get<std::uint64_t>());
      }
    }
    const double duration = p.at("shear").at("segment_displacement").get<double>() /
                            p.at("shear").at("velocity").get<double>();
    const std::uint64_t steps = layer.steps_for(duration);
    return layer::ShearStart{std::move(layer), steps, first_snapshot, time_origin, slip_detector};
  };
  layer::ShearRunControl control;
  control.threads = context.threads();
  control.stop_requested = [&] { return context.stop_requested(); };
  control.progress = [&](double fraction) {
    context.report_progress(fraction, fmt::format("segment {}", segment));
  };
  std::optional<layer::ShearRunResult> run;
  try {
    run.emplace(layer::run_shear(work, start, control, layer::slip_sampling(p)));
  } catch (const layer::ShearRunStopped&) {
    throw StageInterrupted();
  }

  const auto final_checkpoint = work / "layer.ckpt";
  run->layer.save(final_checkpoint);
  context.publish_artifact(final_checkpoint, "layer.ckpt");
  context.publish_artifact(work / "time_series.tsv", "time_series.tsv");
  context.add_table("time_series", "time_series.tsv");
  json names = json::array();
  for (std::size_t k = 0; k < run->snapshot_count; ++k) {
    const std::string name = layer::snapshot_name(run->first_snapshot + k);
    context.publish_artifact(work / "snapshots" / name, "snapshots/" + name);
    names.push_back("snapshots/" + name);
  }
  const json summary{{"segment", segment},
                     {"first_snapshot", run->first_snapshot},
                     {"snapshot_count", run->snapshot_count},
                     {"shear_start_time", run->time_origin},
                     {"steps", run->steps},
                     {"slip_detector", layer::to_json(run->slip_detector)},
                     {"snapshots", names}};
  context.write_artifact("segment.json", summary.dump(2) + "\n");
  std::filesystem::remove_all(work);
  spdlog::info("segment {}: {} steps, {} snapshot(s)", segment, run->steps, run->snapshot_count);
}

}  // namespace gsx::stages

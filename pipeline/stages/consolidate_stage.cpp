// consolidate: loads the packing under the confining stress or force until it settles.
// Consolidation is one engine call, so a stop request abandons it; the next run starts it again.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <gsx/dem/layer.hpp>
#include <nlohmann/json.hpp>

#include "layer/layer_config.hpp"
#include "layer/time_series.hpp"
#include "stages/engine_stages.hpp"

namespace gsx::stages {

void run_consolidate_stage(StageContext& context) {
  const auto& pack = context.inputs().at(0);
  dem::ShearedLayer layer =
      dem::ShearedLayer::load(pack.directory / "layer.ckpt", context.threads());
  const dem::LayerLoad load = layer::loading(context.params());
  const dem::ConsolidationParams params = layer::consolidation(context.params());
  std::string rows = layer::time_series_header();
  dem::LayerCallbacks callbacks;
  callbacks.on_sample = [&](const dem::LayerSample& s) { rows += layer::time_series_row(s, 0.0); };
  callbacks.progress_interval = 2000;
  callbacks.on_progress = [&](std::uint64_t, double time) {
    if (context.stop_requested()) throw StageInterrupted();
    context.report_progress(std::min(0.99, time / params.max_duration), "consolidating");
  };
  const dem::ConsolidationResult result = layer.consolidate(load, params, callbacks);
  if (!result.reached) {
    spdlog::warn("consolidation did not settle within {} s; shearing from where it stopped",
                 params.max_duration);
  }
  const auto& f = result.final_state;
  spdlog::info("consolidated in {} steps: h = {} m, porosity {}, z = {}, sigma_n = {} Pa",
               result.steps, f.thickness, f.porosity, f.coordination, f.normal_stress);
  const auto checkpoint = context.work_directory() / "layer.ckpt";
  layer.save(checkpoint);
  context.publish_artifact(checkpoint, "layer.ckpt");
  context.write_artifact("time_series.tsv", rows);
  context.add_table("time_series", "time_series.tsv");
  const nlohmann::json summary{
      {"reached", result.reached},         {"steps", result.steps},
      {"thickness", f.thickness},          {"porosity", f.porosity},
      {"z_mean", f.coordination},          {"normal_stress", f.normal_stress},
      {"kinetic_energy", f.kinetic_energy}};
  context.write_artifact("consolidation.json", summary.dump(2) + "\n");
  context.report_progress(1.0, "consolidated");
}

}  // namespace gsx::stages

// pack: generates the packing and plates of a layer (dem::ShearedLayer::pack).
#include <spdlog/spdlog.h>

#include <gsx/dem/layer.hpp>

#include "layer/layer_config.hpp"
#include "stages/engine_stages.hpp"

namespace gsx::stages {

void run_pack_stage(StageContext& context) {
  const dem::LayerSpec spec = layer::packing(context.params());
  context.report_progress(0.0, "packing");
  const dem::ShearedLayer layer = dem::ShearedLayer::pack(spec, context.threads());
  const auto checkpoint = context.work_directory() / "layer.ckpt";
  layer.save(checkpoint);
  context.publish_artifact(checkpoint, "layer.ckpt");
  spdlog::info("packed {} grains in {} x {} x {} m", spec.grain_count, spec.length_x,
               spec.thickness_y, spec.depth_z);
  context.report_progress(1.0, "packed");
}

}  // namespace gsx::stages

#include "stages/engine_stages.hpp"

namespace gsx::stages {

void register_engine_stages(StageKindRegistry& registry) {
  registry.set("pack", run_pack_stage);
  registry.set("consolidate", run_consolidate_stage);
  registry.set("shear", run_shear_stage);
  registry.set("analyze", run_analyze_stage);
  registry.set("events", run_events_stage);
  registry.set("report", run_report_stage);
}

}  // namespace gsx::stages

#include "stages/engine_stages.hpp"

namespace gsx::stages {

void register_engine_stages(StageKindRegistry& registry) {
  using dag::StageKind;
  registry.set(StageKind::pack, run_pack_stage);
  registry.set(StageKind::consolidate, run_consolidate_stage);
  registry.set(StageKind::shear, run_shear_stage);
  registry.set(StageKind::analyze, run_analyze_stage);
  registry.set(StageKind::events, run_events_stage);
  registry.set(StageKind::report, run_report_stage);
  registry.set(StageKind::import, run_import_stage);
}

}  // namespace gsx::stages

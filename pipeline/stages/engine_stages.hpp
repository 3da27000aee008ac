#pragma once
// The stage kinds of gsx, each driving the engine through its library interface:
//   pack        dem::ShearedLayer::pack                 -> layer.ckpt
//   consolidate ShearedLayer::consolidate               -> layer.ckpt, time_series.tsv
//   shear       start_shear / advance, one segment      -> layer.ckpt, time_series.tsv,
//               (checkpointed in work/, resumable)         snapshots/*.tsv, segment.json
//   analyze     network::analyze_snapshot per snapshot  -> network.tsv, particles/*.tsv
//   events      network::detect_slip_events on mu(t)    -> events.tsv
//   report      SVG figures of every run                -> *.svg
//   import      a LIGGGHTS run's dumps (copied into the -> time_series.tsv, snapshots/*.tsv,
//               workdir) as a shear segment's files       segment.json, import.json
#include "stages/stage_kinds.hpp"

namespace gsx::stages {

void run_pack_stage(StageContext& context);
void run_consolidate_stage(StageContext& context);
void run_shear_stage(StageContext& context);
void run_analyze_stage(StageContext& context);
void run_events_stage(StageContext& context);
void run_report_stage(StageContext& context);
void run_import_stage(StageContext& context);

void register_engine_stages(StageKindRegistry& registry);

}  // namespace gsx::stages

#pragma once
// A continued run (configuration key "continuation", experiments/experiment.schema.json): it
// shears on from its source's state at continuation.from_displacement under another drive
// velocity, top plate mass or outputs (a velocity step from a steady state). The run's
// configuration without "continuation" is its source; the continued run shares the source's
// pack, consolidation and first shear segments (their keys are the source's, dag/plan.cpp), and
// its own segments, analysis and events cover only the shear after from_displacement.
#include <cstddef>
#include <nlohmann/json.hpp>

#include "experiment/experiment.hpp"

namespace gsx::experiment {

bool is_continued(const nlohmann::json& config);

// The source's configuration: `config` without "continuation".
nlohmann::json source_configuration(const nlohmann::json& config);

// The configuration a run's own shear segments run at: a continued run's source configuration
// with the continuation's shear (displacement: the continuation's own length), plates.mass and
// outputs laid over it; any other run's configuration as it is.
nlohmann::json sheared_configuration(const nlohmann::json& config);

// The source's shear segments a continued run shares: from_displacement / segment_displacement.
std::size_t shared_segment_count(const nlohmann::json& config);

// What the schema cannot say: the continuation starts at a source segment's end within the
// source's shear; a drive spring's velocity stays; the continued configuration passes
// check_run_physics (with the continuation's paths for the values it sets).
void check_continuation(const RunSpec& run, Diagnostics& errors, Diagnostics& warnings);

}  // namespace gsx::experiment

#pragma once
// Sweep x series x protocols -> runs. Works on the canonical document, so the variants' values
// are already SI numbers; reports references it cannot resolve (force_from) as diagnostics.
#include "experiment/experiment.hpp"

namespace gsx::experiment {

std::vector<RunSpec> expand_runs(const nlohmann::json& canonical, Diagnostics& diagnostics);

}  // namespace gsx::experiment

#pragma once
// Checks of one run's configuration that a schema cannot express: sizes that fit together, the
// timestep against the Rayleigh time (via the engine), the quasi-static regime.
#include "experiment/experiment.hpp"

namespace gsx::experiment {

// Errors go to `errors`, doubts that do not stop a run (the inertial number) to `warnings`.
void check_run_physics(const RunSpec& run, Diagnostics& errors, Diagnostics& warnings);

}  // namespace gsx::experiment

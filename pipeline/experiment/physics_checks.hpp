#pragma once
// Checks of one run's configuration that a schema cannot express: sizes that fit together, the
// timestep against the Rayleigh time (via the engine), the quasi-static regime.
#include "experiment/experiment.hpp"

namespace gsx::experiment {

// The most steps a run's shear may take (the paper's full-size runs take about 1e8 per mm).
inline constexpr double kMaxShearSteps = 1e11;

// Errors go to `errors`, doubts that do not stop a run (the inertial number) to `warnings`.
void check_run_physics(const RunSpec& run, Diagnostics& errors, Diagnostics& warnings);

// The JSON pointer where a run's value at a dotted path came from: its sweep, series or protocol
// entry, else the base.
std::string value_pointer(const RunSpec& run, const std::string& dotted);

}  // namespace gsx::experiment

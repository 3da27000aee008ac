#pragma once
// The physics version that enters every stage key: when the engine's results for the same
// parameters would change, this string changes and every stage re-runs.
#include <string>

namespace gsx::stages {

std::string physics_version();

}  // namespace gsx::stages

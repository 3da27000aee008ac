#pragma once
// A small valid experiment document for tests to vary.
#include <nlohmann/json.hpp>

namespace gsx::testing {

nlohmann::json small_experiment();

}  // namespace gsx::testing

#pragma once
// The leaves in which two JSON documents differ, as "dotted.path: old -> new".
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gsx::util {

std::vector<std::string> json_differences(const nlohmann::json& before, const nlohmann::json& after,
                                          const std::string& prefix = "");

}  // namespace gsx::util

#pragma once
// Parts of a run configuration by dotted path ("shear.velocity"): a stage's parameters are the
// paths its kind reads (layer/layer_config.hpp), picked out of the whole configuration with their
// nesting kept, so the same mapping functions read a stage's parameters and a whole
// configuration.
#include <nlohmann/json.hpp>
#include <span>
#include <string_view>

namespace gsx::layer {

// Copies each path of `configuration` that exists into `out`, nested as in the configuration.
void pick_paths(const nlohmann::json& configuration, std::span<const std::string_view> paths,
                nlohmann::json& out);

}  // namespace gsx::layer

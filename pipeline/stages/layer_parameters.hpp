#pragma once
// Stage parameters (canonical JSON, SI) to the DEM layer's typed parameter structs
// (gsx/dem/layer_params.hpp).
#include <gsx/dem/layer_params.hpp>
#include <nlohmann/json.hpp>

namespace gsx::stages {

dem::LayerSpec layer_spec(const nlohmann::json& pack_params);
dem::LayerLoad layer_load(const nlohmann::json& loading);
dem::ConsolidationParams consolidation_params(const nlohmann::json& consolidate_params);
dem::ShearParams shear_params(const nlohmann::json& shear_stage_params);

}  // namespace gsx::stages

#pragma once
// A LayerSample as a row of the time_series table.
#include <gsx/dem/layer_sample.hpp>
#include <string>

namespace gsx::stages {

std::string time_series_header();
// `time_origin` is subtracted from the engine's time (shear stages count from the start of shear).
std::string time_series_row(const dem::LayerSample& sample, double time_origin);

}  // namespace gsx::stages

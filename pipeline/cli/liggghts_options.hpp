#pragma once
// The options `gsx network` and `gsx import liggghts` share for reading LIGGGHTS' dumps.
#include <string>
#include <vector>

#include "gsx/dem/material.hpp"

namespace gsx::cli {

// --material "YOUNGS,POISSON[,DENSITY]" in SI (Pa, 1, kg/m^3): the grains' material, for k_n and
// k_t (and the masses); density 0 when not given; a UserError (kUsage) naming the text otherwise.
dem::Material parse_material_option(const std::string& text);

// The pair/gran/local compute's keywords: --compute-keywords "id force delta" split into words,
// else read from the --liggghts-input script; a UserError saying which to give when neither is.
std::vector<std::string> compute_keywords_option(const std::string& keywords,
                                                 const std::string& input_script,
                                                 const std::string& command);

}  // namespace gsx::cli

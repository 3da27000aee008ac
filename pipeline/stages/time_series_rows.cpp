#include "stages/time_series_rows.hpp"

#include "util/tsv.hpp"

namespace gsx::stages {

std::string time_series_header() {
  return util::tsv_line({"step", "time", "shear_displacement", "mu", "normal_stress",
                         "shear_stress", "thickness", "porosity", "z_mean", "kinetic_energy",
                         "inertial_number"});
}

std::string time_series_row(const dem::LayerSample& s, double time_origin) {
  using util::tsv_number;
  return util::tsv_line(
      {std::to_string(s.step), tsv_number(s.time - time_origin), tsv_number(s.shear_displacement),
       tsv_number(s.mu), tsv_number(s.normal_stress), tsv_number(s.shear_stress),
       tsv_number(s.thickness), tsv_number(s.porosity), tsv_number(s.coordination),
       tsv_number(s.kinetic_energy), tsv_number(s.inertial_number)});
}

}  // namespace gsx::stages

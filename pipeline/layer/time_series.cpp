#include "layer/time_series.hpp"

#include <unistd.h>

#include <stdexcept>

#include "util/atomic_file.hpp"
#include "util/tsv.hpp"

namespace gsx::layer {

std::string time_series_header() {
  return util::tsv_line({"step", "time", "shear_displacement", "mu", "normal_stress",
                         "shear_stress", "thickness", "porosity", "z_mean", "kinetic_energy",
                         "inertial_number", "phase", "drive_displacement", "shear_force",
                         "normal_force", "plate_velocity_x", "plate_velocity_y", "force_ratio"});
}

std::string time_series_row(const dem::LayerSample& s, double time_origin) {
  using util::tsv_number;
  return util::tsv_line(
      {std::to_string(s.step), tsv_number(s.time - time_origin), tsv_number(s.shear_displacement),
       tsv_number(s.mu), tsv_number(s.normal_stress), tsv_number(s.shear_stress),
       tsv_number(s.thickness), tsv_number(s.porosity), tsv_number(s.coordination),
       tsv_number(s.kinetic_energy), tsv_number(s.inertial_number), dem::to_string(s.phase),
       tsv_number(s.drive_displacement), tsv_number(s.shear_force), tsv_number(s.normal_force),
       tsv_number(s.plate_velocity_x), tsv_number(s.plate_velocity_y), tsv_number(s.force_ratio)});
}

TimeSeriesWriter::TimeSeriesWriter(const std::filesystem::path& path) : path_(path) {
  if (!std::filesystem::exists(path)) util::write_file_atomically(path, time_series_header());
  file_ = std::fopen(path.c_str(), "ab");
  if (file_ == nullptr) throw std::runtime_error("cannot open " + path.string());
}

TimeSeriesWriter::~TimeSeriesWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void TimeSeriesWriter::write(const dem::LayerSample& sample, double time_origin) {
  const std::string row = time_series_row(sample, time_origin);
  if (std::fwrite(row.data(), 1, row.size(), file_) != row.size()) {
    throw std::runtime_error("cannot write " + path_.string());
  }
}

void TimeSeriesWriter::sync() {
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) {
    throw std::runtime_error("cannot write " + path_.string());
  }
}

std::uintmax_t TimeSeriesWriter::bytes() const {
  return std::filesystem::file_size(path_);
}

}  // namespace gsx::layer

#pragma once
// A sheared layer run by LIGGGHTS, read back as gsx's own layer (gsx import liggghts): each
// timestep found in both an atoms dump and a pair/gran/local dump (network_io/liggghts_dump.hpp)
// becomes a gsx layer snapshot (layer/snapshot_file.hpp) and a row of the time series
// (layer/time_series.hpp).
//
// Atoms of the gouge types are the grains; the others are plate grains: those below the gouge's
// mean height form the bottom plate, those above it the top plate. Coordinates are moved so that
// the box starts at x = 0 and z = 0, as gsx's layers do. As in gsx (layer_measure.cpp): the
// gouge's force on the top plate's grains gives the normal force F_y and the shear force -F_x;
// sigma = F_y / A and tau = -F_x / A with A the box's x-z area; mu = tau / sigma_applied, the
// paper's tau/sigma with the normal stress the run applied (DESIGN.md); the thickness is between
// the plates' grain-centre planes (their grains' mean y), the porosity between their contact
// surfaces (one mean plate-grain radius inside); z-bar counts gouge-gouge contacts. The shear
// displacement is the top plate's mean x since the first timestep, followed through the periodic
// x boundary grain by grain. Velocities (vx vy vz) and angular velocities (omegax omegay omegaz)
// are taken where the atoms dump has them, else zero (and so is the kinetic energy); masses are
// the material's density times the grains' volumes; the inertial number is gsx's, with the
// run's mean shear velocity for the drive's.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gsx/dem/layer_sample.hpp"
#include "gsx/dem/material.hpp"
#include "network_io/liggghts_dump.hpp"

namespace gsx::liggghts {

struct DumpLayerOptions {
  std::vector<int> gouge_types;
  dem::Material material;     // of the grains: k_n and k_t (eqs. 5-6) and so the PE; masses
  double timestep = 0;        // s, of one LIGGGHTS step
  double applied_stress = 0;  // Pa, the normal stress the run applied (mu's sigma)
  double drive_velocity = 0;  // m/s, the top plate's mean, for the inertial number
};

// One timestep as gsx measures a layer. The time counts from the first timestep converted.
struct DumpLayerFrame {
  dem::LayerSnapshot snapshot;
  dem::LayerSample sample;
  std::array<double, 3> box{};  // lx, ly, lz of the timestep's box (m)
  bool has_velocity = false;    // vx vy vz in the atoms dump
};

// A time-series row of `frame` in the columns of layer::time_series_header(); what the dumps do
// not give (the drive's displacement; the plate's velocity without vx vy vz) is left empty (NULL
// in the database).
std::string time_series_row(const DumpLayerFrame& frame);

// Converts the timesteps of one run in order; it follows the top plate from one to the next.
class DumpLayerReader {
 public:
  // Throws std::invalid_argument when the keywords' columns lack what a layer needs (id, delta,
  // and force or force_normal with force_tangential), or an option is not > 0.
  DumpLayerReader(DumpLayerOptions options, network_io::PairGranLocalColumns layout);

  // Throws network_io::InputError naming the file, line and reason.
  DumpLayerFrame read(const network_io::DumpFrame& atoms, const std::string& atoms_file,
                      const network_io::DumpFrame& contacts, const std::string& contacts_file);

 private:
  DumpLayerOptions options_;
  network_io::PairGranLocalColumns layout_;
  std::optional<std::uint64_t> first_step_;
  double first_top_x_ = 0;
  // Each top-plate atom's x as last seen and as followed through the periodic boundary.
  std::map<std::uint32_t, std::pair<double, double>> top_x_;
};

// A whole run: reads both dumps and hands every timestep they share, converted in order, to
// `visit` with its index and their count; returns the count. Frames left out (a timestep in one
// file only, or repeated) are warned of (network_io::pair_frames_by_timestep). Throws
// network_io::InputError for the files and std::invalid_argument for keywords or options a layer
// cannot be read with.
std::size_t read_layer_run(
    const std::filesystem::path& atoms, const std::filesystem::path& contacts,
    const std::vector<std::string>& compute_keywords, const DumpLayerOptions& options,
    const std::function<void(const DumpLayerFrame&, std::size_t index, std::size_t count)>& visit);

// The options as the import stage's parameters hold them, and back.
nlohmann::json to_json(const DumpLayerOptions& options);
DumpLayerOptions dump_layer_options(const nlohmann::json& params);

}  // namespace gsx::liggghts

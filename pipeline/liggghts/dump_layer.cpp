#include "liggghts/dump_layer.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "gsx/dem/quasi_static.hpp"
#include "network_io/input_error.hpp"
#include "util/tsv.hpp"

namespace gsx::liggghts {
namespace {

using network_io::DumpFrame;
using network_io::InputError;

std::optional<std::size_t> column_of(const DumpFrame& frame, const std::string& name) {
  const auto it = std::find(frame.columns.begin(), frame.columns.end(), name);
  if (it == frame.columns.end()) return std::nullopt;
  return static_cast<std::size_t>(it - frame.columns.begin());
}

// Three named columns (vx vy vz), if the frame has all of them.
std::optional<std::array<std::size_t, 3>> vector_columns(const DumpFrame& frame,
                                                         const std::array<const char*, 3>& names) {
  std::array<std::size_t, 3> columns{};
  for (int a = 0; a < 3; ++a) {
    const auto c = column_of(frame, names[a]);
    if (!c) return std::nullopt;
    columns[a] = *c;
  }
  return columns;
}

dem::Vec3 row_vector(const DumpFrame& frame, std::size_t row, std::size_t first_column) {
  return {frame.at(row, first_column), frame.at(row, first_column + 1),
          frame.at(row, first_column + 2)};
}

}  // namespace

std::string time_series_row(const DumpLayerFrame& frame) {
  using util::tsv_number;
  const dem::LayerSample& s = frame.sample;
  const auto velocity = [&](double v) { return frame.has_velocity ? tsv_number(v) : ""; };
  return util::tsv_line(
      {std::to_string(s.step), tsv_number(s.time), tsv_number(s.shear_displacement),
       tsv_number(s.mu), tsv_number(s.normal_stress), tsv_number(s.shear_stress),
       tsv_number(s.thickness), tsv_number(s.porosity), tsv_number(s.coordination),
       tsv_number(s.kinetic_energy), tsv_number(s.inertial_number), dem::to_string(s.phase), "",
       tsv_number(s.shear_force), tsv_number(s.normal_force), velocity(s.plate_velocity_x),
       velocity(s.plate_velocity_y), tsv_number(s.force_ratio)});
}

DumpLayerReader::DumpLayerReader(DumpLayerOptions options, network_io::PairGranLocalColumns layout)
    : options_(std::move(options)), layout_(layout) {
  if (!layout_.delta) {
    throw std::invalid_argument(
        "the compute pair/gran/local has no delta (the overlap): a layer needs it");
  }
  if (!layout_.force && !(layout_.force_normal && layout_.force_tangential)) {
    throw std::invalid_argument(
        "the compute pair/gran/local has no force (or force_normal and force_tangential): the "
        "plates' forces need it");
  }
  if (!(options_.timestep > 0)) throw std::invalid_argument("the timestep must be > 0");
  if (!(options_.applied_stress > 0)) {
    throw std::invalid_argument("the applied normal stress must be > 0");
  }
  if (!(options_.material.density > 0)) throw std::invalid_argument("the density must be > 0");
}

DumpLayerFrame DumpLayerReader::read(const DumpFrame& atoms, const std::string& atoms_file,
                                     const DumpFrame& contacts, const std::string& contacts_file) {
  // The network (particles by id, contacts with fn, ft, kn, kt) as gsx network reads it.
  const network_io::SnapshotFiles net =
      network_io::liggghts_snapshot(atoms, atoms_file, contacts, contacts_file, layout_,
                                    {options_.gouge_types, options_.material});
  const std::size_t n = net.ids.size();
  const auto id_column = *column_of(atoms, "id");
  std::vector<std::size_t> row_of(n);  // particle (by id order) -> row of the atoms frame
  {
    std::map<std::uint32_t, std::size_t> row_of_id;
    for (std::size_t r = 0; r < atoms.rows(); ++r) {
      row_of_id[static_cast<std::uint32_t>(atoms.at(r, id_column))] = r;
    }
    for (std::size_t k = 0; k < n; ++k) row_of[k] = row_of_id.at(net.ids[k]);
  }
  // Checked present by liggghts_snapshot. Positions from a box that starts at x = 0, z = 0.
  const std::size_t x_column = *column_of(atoms, "x");
  const std::size_t y_column = *column_of(atoms, "y");
  const std::size_t z_column = *column_of(atoms, "z");
  const std::size_t radius_column = *column_of(atoms, "radius");
  std::vector<dem::Vec3> position(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t r = row_of[k];
    position[k] = {atoms.at(r, x_column) - atoms.bounds[0][0], atoms.at(r, y_column),
                   atoms.at(r, z_column) - atoms.bounds[2][0]};
  }

  // Bodies: -1 gouge; plate grains below the gouge's mean height 0 (bottom), above it 1 (top).
  std::size_t gouge = 0;
  double gouge_y = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (net.snapshot.is_plate[k]) continue;
    ++gouge;
    gouge_y += position[k].y();
  }
  if (gouge == 0) {
    throw InputError(atoms_file, atoms.first_line,
                     fmt::format("timestep {}: no atom of the gouge types", atoms.timestep));
  }
  gouge_y /= static_cast<double>(gouge);
  std::vector<std::int32_t> body(n);
  for (std::size_t k = 0; k < n; ++k) {
    body[k] = !net.snapshot.is_plate[k] ? -1 : position[k].y() < gouge_y ? 0 : 1;
  }
  // gsx's order: gouge grains, then the bottom plate's, then the top plate's, each by id.
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return body[a] < body[b]; });
  std::vector<std::int32_t> index_of(n);
  for (std::size_t k = 0; k < n; ++k) index_of[order[k]] = static_cast<std::int32_t>(k);

  DumpLayerFrame frame;
  dem::LayerSnapshot& snap = frame.snapshot;
  dem::LayerSample& s = frame.sample;
  if (!first_step_) first_step_ = atoms.timestep;
  if (atoms.timestep < *first_step_) {
    throw InputError(
        atoms_file, atoms.first_line,
        fmt::format("timestep {} comes after timestep {}", atoms.timestep, *first_step_));
  }
  snap.step = atoms.timestep;
  snap.time = static_cast<double>(atoms.timestep - *first_step_) * options_.timestep;
  snap.grain_count = gouge;
  const auto velocity_columns = vector_columns(atoms, {"vx", "vy", "vz"});
  const auto spin_columns = vector_columns(atoms, {"omegax", "omegay", "omegaz"});
  frame.has_velocity = velocity_columns.has_value();
  for (const std::size_t k : order) {
    const std::size_t r = row_of[k];
    snap.position.push_back(position[k]);
    snap.radius.push_back(atoms.at(r, radius_column));
    snap.body.push_back(body[k]);
    snap.velocity.push_back(velocity_columns ? dem::Vec3(atoms.at(r, (*velocity_columns)[0]),
                                                         atoms.at(r, (*velocity_columns)[1]),
                                                         atoms.at(r, (*velocity_columns)[2]))
                                             : dem::Vec3::Zero());
    snap.angular_velocity.push_back(spin_columns ? dem::Vec3(atoms.at(r, (*spin_columns)[0]),
                                                             atoms.at(r, (*spin_columns)[1]),
                                                             atoms.at(r, (*spin_columns)[2]))
                                                 : dem::Vec3::Zero());
  }

  // The contacts, in the rows' order, with the force on the top plate's grains from the gouge.
  // The force columns are the force on id1 (measured with LIGGGHTS 3.8: the gouge pushes the
  // top plate up).
  dem::Vec3 top_force = dem::Vec3::Zero();
  std::size_t gouge_contacts = 0;
  std::size_t listed = 0;
  for (std::size_t row = 0; row < contacts.rows(); ++row) {
    if (!(contacts.at(row, *layout_.delta) > 0)) continue;  // as liggghts_snapshot leaves out
    const auto& pair = net.snapshot.contacts[listed];
    const auto& f = net.snapshot.forces[listed];
    ++listed;
    dem::ContactRecord c;
    c.i = index_of[pair.i];
    c.j = index_of[pair.j];
    c.overlap = contacts.at(row, *layout_.delta);
    c.fn = f.fn;
    c.ft = f.ft;
    c.kn = f.kn;
    c.kt = f.kt;
    snap.contacts.push_back(c);
    const int body_i = body[pair.i];
    const int body_j = body[pair.j];
    if (body_i < 0 && body_j < 0) ++gouge_contacts;
    const bool on_i = body_i == 1 && body_j < 0;
    const bool on_j = body_j == 1 && body_i < 0;
    if (!on_i && !on_j) continue;
    const dem::Vec3 force_on_i =
        layout_.force ? row_vector(contacts, row, *layout_.force)
                      : dem::Vec3(row_vector(contacts, row, *layout_.force_normal) +
                                  row_vector(contacts, row, *layout_.force_tangential));
    top_force += on_i ? force_on_i : dem::Vec3(-force_on_i);
  }

  // The plates: their grain-centre planes, mean radii, and the top plate's x followed through
  // the periodic boundary.
  const double lx = atoms.bounds[0][1] - atoms.bounds[0][0];
  const double lz = atoms.bounds[2][1] - atoms.bounds[2][0];
  double plate_y[2] = {0, 0};
  double plate_radius[2] = {0, 0};
  std::size_t plate_grains[2] = {0, 0};
  double top_x = 0;
  dem::Vec3 top_velocity = dem::Vec3::Zero();
  double gouge_volume = 0;
  double gouge_diameter = 0;
  double kinetic = 0;
  for (std::size_t q = 0; q < n; ++q) {
    const dem::Vec3& x = snap.position[q];
    const int b = snap.body[q];
    if (b < 0) {
      const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(snap.radius[q], 3);
      const double m = options_.material.density * volume;
      const double inertia = 0.4 * m * snap.radius[q] * snap.radius[q];  // a solid sphere
      gouge_volume += volume;
      gouge_diameter += 2 * snap.radius[q];
      kinetic += 0.5 * m * snap.velocity[q].squaredNorm() +
                 0.5 * inertia * snap.angular_velocity[q].squaredNorm();
      continue;
    }
    plate_y[b] += x.y();
    plate_radius[b] += snap.radius[q];
    ++plate_grains[b];
    if (b == 1) {
      const std::uint32_t id = net.ids[order[q]];
      auto [it, first_seen] = top_x_.try_emplace(id, x.x(), x.x());
      if (!first_seen) {
        double step = x.x() - it->second.first;
        if (atoms.periodic[0]) step -= lx * std::nearbyint(step / lx);
        it->second = {x.x(), it->second.second + step};
      }
      top_x += it->second.second;
      top_velocity += snap.velocity[q];
    }
  }
  for (int b = 0; b < 2; ++b) {
    if (plate_grains[b] == 0) {
      throw InputError(atoms_file, atoms.first_line,
                       fmt::format("timestep {}: no plate grains {} the gouge (atoms of types "
                                   "other than the gouge's)",
                                   atoms.timestep, b == 0 ? "below" : "above"));
    }
    plate_y[b] /= static_cast<double>(plate_grains[b]);
    plate_radius[b] /= static_cast<double>(plate_grains[b]);
  }
  top_x /= static_cast<double>(plate_grains[1]);
  top_velocity /= static_cast<double>(plate_grains[1]);
  if (snap.step == *first_step_) first_top_x_ = top_x;

  for (int a = 0; a < 3; ++a) frame.box[a] = atoms.bounds[a][1] - atoms.bounds[a][0];
  const double area = lx * lz;
  s.step = snap.step;
  s.time = snap.time;
  s.phase = dem::LayerPhase::kShearing;
  s.shear_displacement = top_x - first_top_x_;
  snap.shear_displacement = s.shear_displacement;
  s.shear_force = -top_force.x();
  s.normal_force = top_force.y();
  s.mu = s.shear_force / (options_.applied_stress * area);  // tau / sigma (paper, Method)
  s.force_ratio = s.normal_force > 0 ? s.shear_force / s.normal_force : 0;
  s.normal_stress = s.normal_force / area;
  s.shear_stress = s.shear_force / area;
  s.thickness = plate_y[1] - plate_y[0];
  s.porosity = 1 - gouge_volume / (area * (s.thickness - plate_radius[0] - plate_radius[1]));
  s.coordination = 2.0 * static_cast<double>(gouge_contacts) / static_cast<double>(gouge);
  s.kinetic_energy = kinetic;
  s.inertial_number = dem::inertial_number(options_.drive_velocity / s.thickness,
                                           gouge_diameter / static_cast<double>(gouge),
                                           options_.applied_stress, options_.material.density);
  s.plate_velocity_x = top_velocity.x();
  s.plate_velocity_y = top_velocity.y();
  return frame;
}

std::size_t read_layer_run(
    const std::filesystem::path& atoms_path, const std::filesystem::path& contacts_path,
    const std::vector<std::string>& compute_keywords, const DumpLayerOptions& options,
    const std::function<void(const DumpLayerFrame&, std::size_t index, std::size_t count)>& visit) {
  const auto atoms = network_io::read_dump(atoms_path);
  const auto contacts = network_io::read_dump(contacts_path);
  DumpLayerReader reader(options, network_io::pair_gran_local_columns(
                                      compute_keywords, contacts.front().columns.size()));
  const auto paired = network_io::pair_frames_by_timestep(atoms, atoms_path.string(), contacts,
                                                          contacts_path.string());
  for (const auto& why : paired.left_out) spdlog::warn("{}", why);
  const auto& frames = paired.pairs;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const auto& [a, c] = frames[k];
    visit(reader.read(atoms[a], atoms_path.string(), contacts[c], contacts_path.string()), k,
          frames.size());
  }
  return frames.size();
}

nlohmann::json to_json(const DumpLayerOptions& options) {
  return {{"gouge_types", options.gouge_types},
          {"material",
           {{"youngs_modulus", options.material.youngs_modulus},
            {"poisson_ratio", options.material.poisson_ratio},
            {"density", options.material.density}}},
          {"timestep", options.timestep},
          {"applied_stress", options.applied_stress},
          {"drive_velocity", options.drive_velocity}};
}

DumpLayerOptions dump_layer_options(const nlohmann::json& params) {
  const nlohmann::json& material = params.at("material");
  return {params.at("gouge_types").get<std::vector<int>>(),
          {material.at("youngs_modulus").get<double>(), material.at("poisson_ratio").get<double>(),
           material.at("density").get<double>()},
          params.at("timestep").get<double>(),
          params.at("applied_stress").get<double>(),
          params.at("drive_velocity").get<double>()};
}

}  // namespace gsx::liggghts

#include "experiment/physics_checks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <gsx/dem/layer_params.hpp>
#include <gsx/dem/quasi_static.hpp>
#include <gsx/dem/timestep.hpp>
#include <numbers>
#include <utility>

namespace gsx::experiment {
namespace {

// Densest random packing of spheres; a box asked to hold more solid than this cannot be packed.
constexpr double kMaxSolidFraction = 0.64;
// The neighbour grid has about one cell per largest diameter cubed in the box; past this many its
// memory alone (tens of bytes a cell) outgrows any node, and nothing so sparse is a layer.
constexpr double kMaxGridCells = 1e8;
// Hertz's law (eqs. 3-4) is for overlaps small against the radius.
constexpr double kMaxOverlapFraction = 0.25;
// Steps of the shear alone: about 100 times those of the paper's full-size runs (~1e8 per mm).

}  // namespace

std::string value_pointer(const RunSpec& run, const std::string& dotted) {
  const auto it = run.origins.find(dotted);
  return it != run.origins.end() ? it->second : base_pointer(dotted);
}

void check_run_physics(const RunSpec& run, Diagnostics& errors, Diagnostics& warnings) {
  const auto& c = run.config;
  const std::string in_run = run.label == "base" ? "" : fmt::format(" (run {})", run.label);
  const double d_min = c.at("particles").at("diameter_min").get<double>();
  const double d_max = c.at("particles").at("diameter_max").get<double>();
  if (d_min > d_max) {
    errors.add(
        value_pointer(run, "particles.diameter_min"),
        fmt::format("diameter_min {:g} m exceeds diameter_max {:g} m{}", d_min, d_max, in_run));
    return;
  }
  const double lx = c.at("box").at("lx").get<double>();
  const double ly = c.at("box").at("ly").get<double>();
  const double lz = c.at("box").at("lz").get<double>();
  const double n = static_cast<double>(run.n_particles);
  // Mean volume of a sphere with diameter uniform in [d_min, d_max]: pi/6 <d^3>.
  const double mean_d3 =
      (std::pow(d_max, 4) - std::pow(d_min, 4)) / (4.0 * std::max(d_max - d_min, 1e-300));
  const double solid = n * std::numbers::pi / 6.0 * (d_max > d_min ? mean_d3 : std::pow(d_min, 3));
  const double fraction = solid / (lx * ly * lz);
  if (fraction > kMaxSolidFraction) {
    errors.add(value_pointer(run, "particles.count"),
               fmt::format("{} grains fill {:.2f} of the {:g} x {:g} x {:g} m box, more than the "
                           "{:.2f} a random packing reaches; enlarge the box or lower the count{}",
                           run.n_particles, fraction, lx, ly, lz, kMaxSolidFraction, in_run));
  }
  for (const auto& [axis, length] : {std::pair{"box.lx", lx}, {"box.ly", ly}, {"box.lz", lz}}) {
    if (length < 2.0 * d_max) {
      errors.add(value_pointer(run, axis),
                 fmt::format("{:g} m is less than two largest diameters ({:g} m): "
                             "the box must hold two grains side by side{}",
                             length, 2.0 * d_max, in_run));
    }
  }
  const double grid_cells = (lx / d_max) * (ly / d_max) * (lz / d_max);
  if (grid_cells > kMaxGridCells) {
    errors.add(
        value_pointer(run, "box"),
        fmt::format("the {:g} x {:g} x {:g} m box is {:.1e} largest grain volumes (more "
                    "than {:.0e}): its neighbour grid would not fit in memory, and {} "
                    "grains would fill {:.1e} of it{}",
                    lx, ly, lz, grid_cells, kMaxGridCells, run.n_particles, fraction, in_run));
  }

  gsx::dem::Material material;
  material.youngs_modulus = c.at("material").at("youngs_modulus").get<double>();
  material.poisson_ratio = c.at("material").at("poisson_ratio").get<double>();
  material.density = c.at("material").at("density").get<double>();
  const double rayleigh = gsx::dem::rayleigh_time(0.5 * d_min, material);
  const double max_dt = gsx::dem::kDefaultRayleighFraction * rayleigh;
  const double dt = c.at("timestep").get<double>();
  if (dt > max_dt) {
    errors.add(value_pointer(run, "timestep"),
               fmt::format("{:g} s exceeds {:g} of the Rayleigh time of the smallest grain "
                           "({:g} s), i.e. {:g} s{}",
                           dt, gsx::dem::kDefaultRayleighFraction, rayleigh, max_dt, in_run));
  }

  const double sample_interval = c.at("outputs").at("sample_interval").get<double>();
  const double snapshot_interval = c.at("outputs").at("snapshot_interval").get<double>();
  if (sample_interval < dt) {
    errors.add(value_pointer(run, "outputs.sample_interval"),
               fmt::format("must be at least the timestep {:g} s{}", dt, in_run));
  }
  const double slip_interval = c.at("outputs").at("slip_snapshot_interval").get<double>();
  if (slip_interval > 0 && slip_interval < dt) {
    errors.add(value_pointer(run, "outputs.slip_snapshot_interval"),
               fmt::format("must be 0 or at least the timestep {:g} s{}", dt, in_run));
  }
  const double trigger_drop = c.at("outputs").at("slip_trigger_drop").get<double>();
  const double min_mu_drop = c.at("analysis").at("min_mu_drop").get<double>();
  if (slip_interval > 0 && trigger_drop > min_mu_drop) {
    errors.add(value_pointer(run, "outputs.slip_trigger_drop"),
               fmt::format("must be at most analysis.min_mu_drop {:g}: the slips between the two "
                           "would have no snapshots{}",
                           min_mu_drop, in_run));
  }
  const double major_drop = c.at("analysis").at("major_mu_drop").get<double>();
  if (c.at("analysis").at("micro_mu_drop").get<double>() > major_drop) {
    errors.add(value_pointer(run, "analysis.micro_mu_drop"),
               fmt::format("must be at most analysis.major_mu_drop {:g}: a drop cannot be both a "
                           "microslip and a major slip{}",
                           major_drop, in_run));
  }
  if (snapshot_interval < sample_interval) {
    errors.add(
        value_pointer(run, "outputs.snapshot_interval"),
        fmt::format("must be at least the sample interval {:g} s{}", sample_interval, in_run));
  }
  const double displacement = c.at("shear").at("displacement").get<double>();
  const double segment = c.at("shear").at("segment_displacement").get<double>();
  const double velocity = c.at("shear").at("velocity").get<double>();
  if (segment > displacement) {
    errors.add(value_pointer(run, "shear.segment_displacement"),
               fmt::format("{:g} m is longer than the whole shear displacement {:g} m{}", segment,
                           displacement, in_run));
  }
  if (segment / velocity < snapshot_interval) {
    errors.add(value_pointer(run, "outputs.snapshot_interval"),
               fmt::format("a shear segment lasts {:g} s, less than one snapshot interval{}",
                           segment / velocity, in_run));
  }
  if (run.protocol == "constant_force" && !run.normal_force) {
    errors.add(value_pointer(run, "loading.protocol"),
               "constant_force needs loading.normal_force, or a protocols entry with normal_force "
               "or force_from" +
                   in_run);
  }

  // Inertial number I = gamma_dot d / sqrt(P / rho), gamma_dot = v / h (paper, Method).
  const gsx::dem::LayerLoad load =
      run.normal_force
          ? gsx::dem::LayerLoad{gsx::dem::LoadingProtocol::kConstantForce, 0, *run.normal_force}
          : gsx::dem::LayerLoad{gsx::dem::LoadingProtocol::kConstantPressure, run.confining_stress,
                                0};
  const double pressure = gsx::dem::applied_stress(load, lx, lz);
  // Overlap under the confining stress, with about one contact per d^2 of plate carrying
  // F = sigma d^2: Hertz with R* = d/4 gives delta / R = 2 (3 sigma / (2 E*))^(2/3).
  const double e_star =
      material.youngs_modulus / (2.0 * (1.0 - material.poisson_ratio * material.poisson_ratio));
  const double overlap_fraction = 2.0 * std::pow(1.5 * pressure / e_star, 2.0 / 3.0);
  if (!(overlap_fraction <= kMaxOverlapFraction)) {
    errors.add(
        value_pointer(run, run.normal_force ? "loading.normal_force" : "loading.confining_stress"),
        fmt::format("a confining stress of {:g} Pa would press grains of E* = {:g} Pa into "
                    "each other by about {:.2g} of their radius; Hertz's law (eqs. 3-4) "
                    "holds for small overlaps, at most {:g}{}",
                    pressure, e_star, overlap_fraction, kMaxOverlapFraction, in_run));
  }
  const double shear_steps = displacement / velocity / dt;
  if (!(shear_steps <= kMaxShearSteps)) {
    errors.add(value_pointer(run, "timestep"),
               fmt::format("the shear alone would take {:.1e} steps of {:g} s (more than {:.0e}; "
                           "the paper's full-size runs take about 1e8 per mm){}",
                           shear_steps, dt, kMaxShearSteps, in_run));
  }
  const double d_mean = 0.5 * (d_min + d_max);
  const double inertial =
      gsx::dem::inertial_number(velocity / ly, d_mean, pressure, material.density);
  if (inertial > gsx::dem::kQuasiStaticLimit) {
    warnings.add(value_pointer(run, "shear.velocity"),
                 fmt::format("inertial number about {:.1e} > {:g}: the layer would leave the "
                             "quasi-static regime{}",
                             inertial, gsx::dem::kQuasiStaticLimit, in_run));
  }
}

}  // namespace gsx::experiment

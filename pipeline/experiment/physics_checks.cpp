#include "experiment/physics_checks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <gsx/dem/layer_params.hpp>
#include <gsx/dem/quasi_static.hpp>
#include <gsx/dem/timestep.hpp>
#include <numbers>

namespace gsx::experiment {
namespace {

// Densest random packing of spheres; a box asked to hold more solid than this cannot be packed.
constexpr double kMaxSolidFraction = 0.64;

std::string where(const RunSpec& run, const std::string& dotted) {
  const auto it = run.origins.find(dotted);
  return it != run.origins.end() ? it->second : base_pointer(dotted);
}

}  // namespace

void check_run_physics(const RunSpec& run, Diagnostics& errors, Diagnostics& warnings) {
  const auto& c = run.config;
  const std::string in_run = run.label == "base" ? "" : fmt::format(" (run {})", run.label);
  const double d_min = c["particles"]["diameter_min"].get<double>();
  const double d_max = c["particles"]["diameter_max"].get<double>();
  if (d_min > d_max) {
    errors.add(
        where(run, "particles.diameter_min"),
        fmt::format("diameter_min {:g} m exceeds diameter_max {:g} m{}", d_min, d_max, in_run));
    return;
  }
  const double lx = c["box"]["lx"].get<double>();
  const double ly = c["box"]["ly"].get<double>();
  const double lz = c["box"]["lz"].get<double>();
  const double n = static_cast<double>(run.n_particles);
  // Mean volume of a sphere with diameter uniform in [d_min, d_max]: pi/6 <d^3>.
  const double mean_d3 =
      (std::pow(d_max, 4) - std::pow(d_min, 4)) / (4.0 * std::max(d_max - d_min, 1e-300));
  const double solid = n * std::numbers::pi / 6.0 * (d_max > d_min ? mean_d3 : std::pow(d_min, 3));
  const double fraction = solid / (lx * ly * lz);
  if (fraction > kMaxSolidFraction) {
    errors.add(where(run, "particles.count"),
               fmt::format("{} grains fill {:.2f} of the {:g} x {:g} x {:g} m box, more than the "
                           "{:.2f} a random packing reaches; enlarge the box or lower the count{}",
                           run.n_particles, fraction, lx, ly, lz, kMaxSolidFraction, in_run));
  }
  if (lz < 2.0 * d_max || lx < 2.0 * d_max) {
    errors.add(where(run, lz < 2.0 * d_max ? "box.lz" : "box.lx"),
               fmt::format("box must be at least two largest diameters ({:g} m) in x and z{}",
                           2.0 * d_max, in_run));
  }

  gsx::dem::Material material;
  material.youngs_modulus = c["material"]["youngs_modulus"].get<double>();
  material.poisson_ratio = c["material"]["poisson_ratio"].get<double>();
  material.density = c["material"]["density"].get<double>();
  const double rayleigh = gsx::dem::rayleigh_time(0.5 * d_min, material);
  const double max_dt = gsx::dem::kDefaultRayleighFraction * rayleigh;
  const double dt = c["timestep"].get<double>();
  if (dt > max_dt) {
    errors.add(where(run, "timestep"),
               fmt::format("{:g} s exceeds {:g} of the Rayleigh time of the smallest grain "
                           "({:g} s), i.e. {:g} s{}",
                           dt, gsx::dem::kDefaultRayleighFraction, rayleigh, max_dt, in_run));
  }

  const double sample_interval = c["outputs"]["sample_interval"].get<double>();
  const double snapshot_interval = c["outputs"]["snapshot_interval"].get<double>();
  if (sample_interval < dt) {
    errors.add(where(run, "outputs.sample_interval"),
               fmt::format("must be at least the timestep {:g} s{}", dt, in_run));
  }
  const double slip_interval = c["outputs"]["slip_snapshot_interval"].get<double>();
  if (slip_interval > 0 && slip_interval < dt) {
    errors.add(where(run, "outputs.slip_snapshot_interval"),
               fmt::format("must be 0 or at least the timestep {:g} s{}", dt, in_run));
  }
  const double trigger_drop = c["outputs"]["slip_trigger_drop"].get<double>();
  const double min_mu_drop = c["analysis"]["min_mu_drop"].get<double>();
  if (slip_interval > 0 && trigger_drop > min_mu_drop) {
    errors.add(where(run, "outputs.slip_trigger_drop"),
               fmt::format("must be at most analysis.min_mu_drop {:g}: the slips between the two "
                           "would have no snapshots{}",
                           min_mu_drop, in_run));
  }
  if (snapshot_interval < sample_interval) {
    errors.add(
        where(run, "outputs.snapshot_interval"),
        fmt::format("must be at least the sample interval {:g} s{}", sample_interval, in_run));
  }
  const double displacement = c["shear"]["displacement"].get<double>();
  const double segment = c["shear"]["segment_displacement"].get<double>();
  const double velocity = c["shear"]["velocity"].get<double>();
  if (segment > displacement) {
    errors.add(where(run, "shear.segment_displacement"),
               fmt::format("{:g} m is longer than the whole shear displacement {:g} m{}", segment,
                           displacement, in_run));
  }
  if (segment / velocity < snapshot_interval) {
    errors.add(where(run, "outputs.snapshot_interval"),
               fmt::format("a shear segment lasts {:g} s, less than one snapshot interval{}",
                           segment / velocity, in_run));
  }
  if (run.protocol == "constant_force" && !run.normal_force) {
    errors.add(where(run, "loading.protocol"),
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
  const double d_mean = 0.5 * (d_min + d_max);
  const double inertial =
      gsx::dem::inertial_number(velocity / ly, d_mean, pressure, material.density);
  if (inertial > gsx::dem::kQuasiStaticLimit) {
    warnings.add(where(run, "shear.velocity"),
                 fmt::format("inertial number about {:.1e} > {:g}: the layer would leave the "
                             "quasi-static regime{}",
                             inertial, gsx::dem::kQuasiStaticLimit, in_run));
  }
}

}  // namespace gsx::experiment

// ShearedLayer: consolidation, shear and the per-step schedule of outputs (layer.hpp).
#include "gsx/dem/layer.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "gsx/dem/packing_random.hpp"
#include "layer_state.hpp"

namespace gsx::dem {
namespace {

using detail::require;

void validate(const LayerLoad& load) {
  if (load.protocol == LoadingProtocol::kConstantPressure) {
    require(load.normal_stress > 0, "load.normal_stress", "must be > 0");
  } else {
    require(load.normal_force > 0, "load.normal_force", "must be > 0");
  }
}

void validate(const ConsolidationParams& p) {
  require(p.compression_speed > 0, "consolidation.compression_speed", "must be > 0");
  require(p.kinetic_energy_tolerance > 0, "consolidation.kinetic_energy_tolerance", "must be > 0");
  require(p.plate_speed_tolerance > 0, "consolidation.plate_speed_tolerance", "must be > 0");
  require(p.force_tolerance > 0, "consolidation.force_tolerance", "must be > 0");
  require(p.check_interval > 0, "consolidation.check_interval", "must be > 0");
  require(p.consecutive_checks >= 1, "consolidation.consecutive_checks", "must be >= 1");
  require(p.max_duration > 0, "consolidation.max_duration", "must be > 0");
  require(p.sample_interval >= 0, "consolidation.sample_interval", "must be >= 0");
  require(!p.friction || (*p.friction >= 0 && std::isfinite(*p.friction)), "consolidation.friction",
          "must be >= 0");
}

void validate(const ShearParams& p) {
  require(std::isfinite(p.velocity) && p.velocity >= 0, "shear.velocity", "must be >= 0");
  require(std::isfinite(p.drive_stiffness) && p.drive_stiffness >= 0, "shear.drive_stiffness",
          "must be >= 0 (0: no drive spring)");
  require(p.sample_interval >= 0, "shear.sample_interval", "must be >= 0");
  require(p.snapshot_interval >= 0, "shear.snapshot_interval", "must be >= 0");
}

bool due(std::uint64_t step, std::uint64_t origin, std::uint64_t every) {
  return every > 0 && step >= origin && (step - origin) % every == 0;
}

// Kinetic energy of the gouge grains that touch something. Rattlers (no contact, no gravity, no
// rolling resistance) may drift or spin for ever and say nothing about the skeleton's rest.
double skeleton_kinetic_energy(const detail::LayerState& s) {
  const World& world = *s.world;
  const Particles& p = world.particles();
  const std::size_t n = s.spec.grain_count;
  std::vector<bool> touching(n, false);
  for (const ContactRecord& c : world.contacts()) {
    if (c.overlap <= 0) continue;
    if (static_cast<std::size_t>(c.i) < n) touching[c.i] = true;
    if (c.j >= 0 && static_cast<std::size_t>(c.j) < n) touching[c.j] = true;
  }
  double energy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!touching[i]) continue;
    energy += detail::grain_kinetic_energy(p, i);
  }
  return energy;
}

// The consolidation criterion of ConsolidationParams.
bool at_equilibrium(const detail::LayerState& s, const LayerSample& now) {
  const ConsolidationParams& p = s.consolidation;
  const double sigma = s.applied_stress();
  const double d3 = s.mean_diameter * s.mean_diameter * s.mean_diameter;
  const double energy_scale = static_cast<double>(s.spec.grain_count) * sigma * d3;
  const RigidBody& top = s.world->bodies()[detail::kTopPlate];
  return skeleton_kinetic_energy(s) <= p.kinetic_energy_tolerance * energy_scale &&
         top.velocity.norm() <= p.plate_speed_tolerance &&
         std::abs(now.normal_force - s.load_force()) <= p.force_tolerance * s.load_force();
}

}  // namespace

namespace detail {

void compute_derived(LayerState& state) {
  const Particles& p = state.world->particles();
  double volume = 0;
  double diameter = 0;
  for (std::size_t i = 0; i < state.spec.grain_count; ++i) {
    volume += 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i];
    diameter += 2 * p.radius[i];
  }
  state.gouge_volume = volume;
  state.mean_diameter = diameter / static_cast<double>(state.spec.grain_count);
  // The plates' grains follow the gouge's, body 0 (bottom) then body 1 (top).
  double radius_sum[2] = {0, 0};
  double grains[2] = {0, 0};
  for (std::size_t i = state.spec.grain_count; i < p.size(); ++i) {
    const auto plate = static_cast<std::size_t>(p.body[i]);
    radius_sum[plate] += p.radius[i];
    grains[plate] += 1;
  }
  state.bottom_plate_mean_radius = radius_sum[kBottomPlate] / grains[kBottomPlate];
  state.top_plate_mean_radius = radius_sum[kTopPlate] / grains[kTopPlate];
}

}  // namespace detail

ShearedLayer::ShearedLayer(std::unique_ptr<detail::LayerState> state) : state_(std::move(state)) {}
ShearedLayer::ShearedLayer(ShearedLayer&&) noexcept = default;
ShearedLayer& ShearedLayer::operator=(ShearedLayer&&) noexcept = default;
ShearedLayer::~ShearedLayer() = default;

std::uint64_t ShearedLayer::steps_for(double duration) const {
  if (!(duration > 0)) return 0;
  const double steps = std::round(duration / state_->world->params().timestep);
  return steps < 1 ? 1 : static_cast<std::uint64_t>(steps);
}

ConsolidationResult ShearedLayer::consolidate(const LayerLoad& load,
                                              const ConsolidationParams& params,
                                              const LayerCallbacks& callbacks) {
  detail::LayerState& s = *state_;
  if (s.phase != LayerPhase::kPacked) {
    throw std::logic_error(std::string("consolidate: the layer is ") + to_string(s.phase) +
                           ", not packed");
  }
  validate(load);
  validate(params);
  s.load = load;
  s.consolidation = params;
  World& world = *s.world;
  detail::begin_descent(world.mutable_bodies()[detail::kTopPlate], params.compression_speed);
  if (params.friction) {
    world.set_pair_friction(detail::kGrainMaterial, detail::kGrainMaterial, *params.friction);
  }
  s.phase = LayerPhase::kCompressing;
  s.consolidation_start_step = world.step_count();
  s.consecutive_checks_met = 0;
  const std::uint64_t check_every = steps_for(params.check_interval);
  const std::uint64_t sample_every = steps_for(params.sample_interval);
  const std::uint64_t max_steps = steps_for(params.max_duration);
  ConsolidationResult result;
  while (s.phase != LayerPhase::kConsolidated) {
    world.step();
    const std::uint64_t step = world.step_count();
    RigidBody& plate = world.mutable_bodies()[detail::kTopPlate];
    if (s.phase == LayerPhase::kCompressing && detail::gouge_carries_load(s, plate)) {
      detail::release_under_load(s, plate);
      s.phase = LayerPhase::kSettling;
    }
    const bool check =
        s.phase == LayerPhase::kSettling && due(step, s.consolidation_start_step, check_every);
    if (check || due(step, s.consolidation_start_step, sample_every)) {
      const LayerSample now = sample();
      if (check) {
        s.consecutive_checks_met = at_equilibrium(s, now) ? s.consecutive_checks_met + 1 : 0;
        result.reached = s.consecutive_checks_met >= params.consecutive_checks;
      }
      if (callbacks.on_sample && due(step, s.consolidation_start_step, sample_every)) {
        callbacks.on_sample(now);
      }
    }
    if (callbacks.on_progress && due(step, 0, callbacks.progress_interval)) {
      callbacks.on_progress(step, world.time());
    }
    if (result.reached || step - s.consolidation_start_step >= max_steps) {
      s.phase = LayerPhase::kConsolidated;
    }
  }
  if (params.friction) {
    world.set_pair_friction(detail::kGrainMaterial, detail::kGrainMaterial, s.spec.friction);
  }
  result.steps = world.step_count() - s.consolidation_start_step;
  result.final_state = sample();
  return result;
}

void ShearedLayer::start_shear(const ShearParams& params) {
  detail::LayerState& s = *state_;
  if (s.phase != LayerPhase::kConsolidated) {
    throw std::logic_error(std::string("start_shear: the layer is ") + to_string(s.phase) +
                           ", not consolidated");
  }
  validate(params);
  s.shear = params;
  RigidBody& top = s.world->mutable_bodies()[detail::kTopPlate];
  s.shear_start_step = s.world->step_count();
  s.plate_x_at_shear_start = top.position.x();
  s.quasi_static = true;
  s.max_inertial_number = 0;
  detail::begin_drive(top, params);
  s.phase = LayerPhase::kShearing;
}

void ShearedLayer::change_shear(const ShearParams& params, std::optional<double> top_plate_mass) {
  detail::LayerState& s = *state_;
  if (s.phase != LayerPhase::kShearing) {
    throw std::logic_error(std::string("change_shear: the layer is ") + to_string(s.phase) +
                           ", not shearing");
  }
  validate(params);
  detail::require(params.drive_stiffness == s.shear.drive_stiffness, "shear.drive_stiffness",
                  "cannot change within a shear");
  detail::require(params.drive_stiffness == 0 || params.velocity == s.shear.velocity,
                  "shear.velocity",
                  "cannot change under a drive spring (its driver would jump: it is at the "
                  "velocity times the shear's time)");
  RigidBody& top = s.world->mutable_bodies()[detail::kTopPlate];
  if (top_plate_mass) {
    detail::require(std::isfinite(*top_plate_mass) && *top_plate_mass >= 0, "plates.mass",
                    "must be >= 0 (0: the mass of its grains)");
    double mass = *top_plate_mass;
    if (mass == 0) {
      for (std::int32_t m : top.members) mass += s.world->particles().mass[m];
    }
    top.mass = mass;
    s.spec.plate_mass = *top_plate_mass;
  }
  if (params.velocity != s.shear.velocity) detail::begin_drive(top, params);
  s.shear = params;
}

void ShearedLayer::perturb_gouge(double amplitude, std::uint64_t seed) {
  detail::LayerState& s = *state_;
  detail::require(std::isfinite(amplitude) && amplitude >= 0 && amplitude < 0.005 * s.spec.d_min,
                  "perturbation.amplitude",
                  "must be >= 0 and below 0.01 of the smallest grain radius (a perturbation, not a "
                  "rearrangement)");
  PackingRandom random(seed);
  Particles& p = s.world->mutable_particles();
  for (std::size_t i = 0; i < s.spec.grain_count; ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      p.position[i][axis] += random.uniform(-amplitude, amplitude);
    }
  }
}

void ShearedLayer::advance(std::uint64_t steps, const LayerCallbacks& callbacks) {
  detail::LayerState& s = *state_;
  if (s.phase != LayerPhase::kConsolidated && s.phase != LayerPhase::kShearing) {
    throw std::logic_error(std::string("advance: the layer is ") + to_string(s.phase) +
                           "; consolidate it first");
  }
  World& world = *s.world;
  const std::uint64_t sample_every = steps_for(s.shear.sample_interval);
  const std::uint64_t snapshot_every = steps_for(s.shear.snapshot_interval);
  const bool shearing = s.phase == LayerPhase::kShearing;
  for (std::uint64_t n = 0; n < steps; ++n) {
    world.step();
    const std::uint64_t step = world.step_count();
    if (shearing && due(step, s.shear_start_step, sample_every)) {
      const LayerSample row = sample();
      const bool quasi_static = !(row.inertial_number > kQuasiStaticLimit);
      s.max_inertial_number = std::max(s.max_inertial_number, row.inertial_number);
      if (quasi_static != s.quasi_static) {
        s.quasi_static = quasi_static;
        if (callbacks.on_regime_change) {
          callbacks.on_regime_change({step, row.time, row.inertial_number, quasi_static});
        }
      }
      if (callbacks.on_sample) callbacks.on_sample(row);
    }
    if (shearing && callbacks.on_snapshot && due(step, s.shear_start_step, snapshot_every)) {
      callbacks.on_snapshot(snapshot());
    }
    if (callbacks.on_progress && due(step, 0, callbacks.progress_interval)) {
      callbacks.on_progress(step, world.time());
    }
  }
}

LayerSample ShearedLayer::sample() const {
  return detail::measure_sample(*state_);
}
LayerSnapshot ShearedLayer::snapshot() const {
  return detail::take_snapshot(*state_);
}
LayerPhase ShearedLayer::phase() const {
  return state_->phase;
}
const LayerSpec& ShearedLayer::spec() const {
  return state_->spec;
}
const LayerLoad& ShearedLayer::load() const {
  return state_->load;
}
const ShearParams& ShearedLayer::shear_params() const {
  return state_->shear;
}
double ShearedLayer::load_force() const {
  return state_->load_force();
}
std::uint64_t ShearedLayer::shear_start_step() const {
  return state_->shear_start_step;
}
const World& ShearedLayer::world() const {
  return *state_->world;
}
double ShearedLayer::max_inertial_number() const {
  return state_->max_inertial_number;
}

}  // namespace gsx::dem

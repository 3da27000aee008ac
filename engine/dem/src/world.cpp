// World: building, validation and set-up. The time loop is in world_step.cpp, the contact forces
// in world_forces.cpp, state access and records in world_state.cpp.
#include "gsx/dem/world.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace gsx::dem {

World::World(MaterialTable materials, WorldParams params)
    : materials_(std::move(materials)), params_(std::move(params)) {
  threads_ = params_.threads > 0 ? params_.threads : omp_get_max_threads();
  team_size_ = TeamSizeGovernor(threads_);
}

int World::add_particle(const ParticleSpec& spec) {
  if (initialized_) throw ConfigError("add_particle after initialize()");
  if (!(spec.radius > 0) || !std::isfinite(spec.radius)) {
    throw ConfigError("particle " + std::to_string(particles_.size()) + ": radius must be > 0");
  }
  if (spec.material < 0 || spec.material >= materials_.size()) {
    throw ConfigError("particle " + std::to_string(particles_.size()) +
                      ": material index out of range");
  }
  const double density = materials_.material(spec.material).density;
  const double mass =
      density * 4.0 / 3.0 * std::numbers::pi * spec.radius * spec.radius * spec.radius;
  Particles& p = particles_;
  p.position.push_back(spec.position);
  p.velocity.push_back(spec.velocity);
  p.angular_velocity.push_back(spec.angular_velocity);
  p.force.push_back(Vec3::Zero());
  p.torque.push_back(Vec3::Zero());
  p.image.push_back({0, 0, 0});
  p.radius.push_back(spec.radius);
  p.mass.push_back(mass);
  p.inertia.push_back(0.4 * mass * spec.radius * spec.radius);
  p.material.push_back(spec.material);
  p.body.push_back(-1);
  return static_cast<int>(p.size()) - 1;
}

int World::add_wall(const Wall& wall) {
  if (initialized_) throw ConfigError("add_wall after initialize()");
  const std::string which = "wall " + std::to_string(walls_.size());
  const double norm = wall.normal.norm();
  if (!(norm > 0) || !std::isfinite(norm)) throw ConfigError(which + ": normal must be non-zero");
  if (wall.material < 0 || wall.material >= materials_.size()) {
    throw ConfigError(which + ": material index out of range");
  }
  Wall w = wall;
  w.normal /= norm;
  walls_.push_back(w);
  return static_cast<int>(walls_.size()) - 1;
}

int World::add_body(const RigidBodySpec& spec) {
  if (initialized_) throw ConfigError("add_body after initialize()");
  const int k = static_cast<int>(bodies_.size());
  const std::string which = "body " + std::to_string(k);
  if (spec.members.empty()) throw ConfigError(which + ": has no members");
  const bool any_free = std::any_of(spec.motion.begin(), spec.motion.end(),
                                    [](AxisMotion m) { return m == AxisMotion::kFree; });
  if (any_free && !(spec.mass > 0)) {
    throw ConfigError(which + ": a free axis needs a body mass > 0");
  }
  RigidBody body;
  body.motion = spec.motion;
  body.mass = spec.mass;
  body.external_force = spec.external_force;
  body.members = spec.members;
  std::sort(body.members.begin(), body.members.end());
  Vec3 centre = Vec3::Zero();
  for (std::size_t m = 0; m < body.members.size(); ++m) {
    const std::int32_t i = body.members[m];
    if (i < 0 || static_cast<std::size_t>(i) >= particles_.size()) {
      throw ConfigError(which + ": member " + std::to_string(i) + " is not a particle");
    }
    if (particles_.body[i] >= 0 || (m > 0 && body.members[m - 1] == i)) {
      throw ConfigError(which + ": particle " + std::to_string(i) +
                        " is already a member of a body");
    }
    particles_.body[i] = k;
    centre += particles_.position[i];
  }
  body.position = centre / static_cast<double>(body.members.size());
  for (int a = 0; a < 3; ++a) {
    body.velocity[a] = spec.motion[a] == AxisMotion::kFixed ? 0.0 : spec.velocity[a];
  }
  for (std::int32_t i : body.members)
    body.member_offsets.push_back(particles_.position[i] - body.position);
  bodies_.push_back(std::move(body));
  controllers_.emplace_back();
  return k;
}

void World::set_body_controller(int body, BodyController controller) {
  controllers_.at(static_cast<std::size_t>(body)) = std::move(controller);
}

void World::add_observer(StepObserver observer) {
  observers_.push_back(std::move(observer));
}

void World::set_clock(std::uint64_t step, double time) {
  step_ = step;
  time_ = time;
}

void World::validate() const {
  const Box& box = params_.box;
  for (int a = 0; a < 3; ++a) {
    if (!(box.hi[a] > box.lo[a])) throw ConfigError("box: hi must exceed lo on every axis");
  }
  check_timestep(params_.timestep,
                 timestep_limit(particles_, materials_, params_.max_rayleigh_fraction), materials_,
                 params_.max_rayleigh_fraction);
  // Every pair of materials that can touch needs an entry.
  std::vector<bool> used(static_cast<std::size_t>(materials_.size()), false);
  for (std::int32_t m : particles_.material) used[m] = true;
  for (int a = 0; a < materials_.size(); ++a) {
    if (!used[a]) continue;
    for (int b = a; b < materials_.size(); ++b) {
      if (used[b]) materials_.pair(a, b);
    }
    for (const Wall& w : walls_) materials_.pair(a, w.material);
  }
  double r_max = 0;
  for (double r : particles_.radius) r_max = std::max(r_max, r);
  const double skin = params_.skin;
  if (!(skin >= 0)) throw ConfigError("skin must be >= 0");
  for (int a = 0; a < 3; ++a) {
    if (box.periodic[a] && box.hi[a] - box.lo[a] <= 2 * (2 * r_max + skin)) {
      throw ConfigError(
          "box: a periodic axis must be longer than twice the largest diameter "
          "plus twice the skin");
    }
  }
}

void World::build_pair_params() {
  const int n = materials_.size();
  pair_params_.assign(static_cast<std::size_t>(n * n), HertzHistoryParams{});
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      if (materials_.has_pair(a, b)) {
        pair_params_[a * n + b] = make_hertz_history_params(
            materials_.material(a), materials_.material(b), materials_.pair(a, b));
      }
    }
  }
  wall_params_.assign(walls_.size() * static_cast<std::size_t>(n), HertzHistoryParams{});
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    for (int a = 0; a < n; ++a) {
      if (!materials_.has_pair(a, walls_[k].material)) continue;
      HertzHistoryParams p = pair_params_[a * n + walls_[k].material];
      if (!walls_[k].frictional) p.friction = 0;
      wall_params_[k * n + a] = p;
    }
  }
}

void World::set_pair_friction(int a, int b, double friction) {
  materials_.set_friction(a, b, friction);
  if (initialized_) build_pair_params();
}

const HertzHistoryParams& World::pair_params(int a, int b) const {
  materials_.pair(a, b);  // throws naming the materials if missing
  return pair_params_.at(static_cast<std::size_t>(a * materials_.size() + b));
}

void World::prepare() {
  if (params_.skin == 0) {
    double r_max = 0;
    for (double r : particles_.radius) r_max = std::max(r_max, r);
    params_.skin = 0.2 * r_max;
  }
  validate();
  build_pair_params();
  const std::size_t n = particles_.size();
  history_.reset_walls(n, walls_.size());
  wall_scalars_.assign(n * walls_.size(), ContactScalars{});
  force_from_free_.assign(n, Vec3::Zero());
  initialized_ = true;
}

void World::initialize() {
  prepare();
  wrap_free_particles();
  place_members();
  rebuild_neighbors();
  compute_forces(false);
  records_valid_ = true;
}

void World::resume() {
  prepare();
  rebuild_neighbors();
  history_.apply_pending(neighbors_, particles_.size());
  records_valid_ = false;
}

}  // namespace gsx::dem

// The time loop (velocity Verlet) in the order documented in world.hpp, and the neighbour-list
// update (the history store hands the tangential history over to the new list).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "gsx/dem/world.hpp"

namespace gsx::dem {

void World::step() {
  if (!initialized_) throw ConfigError("World::step() before initialize() or resume()");
  const auto start = std::chrono::steady_clock::now();
  const double moved_squared = kick_drift_place();  // steps 1-4
  if (neighbors_.needs_rebuild(moved_squared, particles_.size())) rebuild_neighbors();
  compute_forces(true);
  records_valid_ = true;
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    if (controllers_[k]) controllers_[k](*this, bodies_[k]);
  }
  half_kick();
  ++step_;
  time_ += params_.timestep;
  for (const StepObserver& observer : observers_) observer(*this);
  if (particles_.size() >= 512) {  // smaller systems run every loop on one thread
    team_size_.record(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
}

void World::run(std::uint64_t steps) {
  for (std::uint64_t s = 0; s < steps; ++s) step();
}

void World::kick_bodies() {
  const double h = 0.5 * params_.timestep;
  for (RigidBody& b : bodies_) {
    for (int a = 0; a < 3; ++a) {
      if (b.motion[a] != AxisMotion::kFree) continue;
      const double total = b.contact_force[a] + b.external_force[a] + b.mass * params_.gravity[a];
      b.velocity[a] += (h / b.mass) * total;
    }
  }
}

// Steps 1-4 in one pass over the particles (each particle's updates are independent of every
// other particle's, and the bodies', which come first, of the particles'), measuring on the way
// the largest squared displacement since the neighbour list was built.
double World::kick_drift_place() {
  kick_bodies();
  const double dt = params_.timestep;
  for (RigidBody& b : bodies_) {
    for (int a = 0; a < 3; ++a) {
      if (b.motion[a] == AxisMotion::kFixed) {
        b.velocity[a] = 0;
      } else {
        b.position[a] += dt * b.velocity[a];
      }
    }
  }
  const double h = 0.5 * params_.timestep;
  const Box box = params_.box;
  const PeriodicImage minimum_image(box);
  Vec3* const x = particles_.position.data();
  Vec3* const v = particles_.velocity.data();
  Vec3* const w = particles_.angular_velocity.data();
  const Vec3* const f = particles_.force.data();
  const Vec3* const t = particles_.torque.data();
  const double* const m = particles_.mass.data();
  const double* const inertia = particles_.inertia.data();
  const std::int32_t* const body = particles_.body.data();
  std::array<std::int32_t, 3>* const image = particles_.image.data();
  const long long n = static_cast<long long>(particles_.size());
  // Not built for these particles: the list is due anyway, and nothing is measured.
  const bool measure = neighbors_.built_for(particles_.size());
  double largest = 0;
#pragma omp parallel num_threads(team_size_.team()) if (n >= 512)
  {
    double moved = 0;
#pragma omp for schedule(static) nowait
    for (long long i = 0; i < n; ++i) {
      if (body[i] >= 0) continue;
      v[i] += (h / m[i]) * f[i];
      w[i] += (h / inertia[i]) * t[i];
      x[i] += dt * v[i];
      box.wrap(x[i], image[i]);
      if (measure) {
        moved = std::max(moved, neighbors_.squared_displacement(static_cast<std::size_t>(i), x[i],
                                                                minimum_image));
      }
    }
    for (const RigidBody& b : bodies_) {
      const long long members = static_cast<long long>(b.members.size());
#pragma omp for schedule(static) nowait
      for (long long k = 0; k < members; ++k) {
        const std::int32_t i = b.members[static_cast<std::size_t>(k)];
        place_member(b, static_cast<std::size_t>(k));
        if (measure) {
          moved = std::max(moved, neighbors_.squared_displacement(static_cast<std::size_t>(i), x[i],
                                                                  minimum_image));
        }
      }
    }
#pragma omp critical
    largest = std::max(largest, moved);
  }
  return largest;
}

// The second half-kick; members take their body's new velocity.
void World::half_kick() {
  kick_bodies();
  const double h = 0.5 * params_.timestep;
  Vec3* const v = particles_.velocity.data();
  Vec3* const w = particles_.angular_velocity.data();
  const Vec3* const f = particles_.force.data();
  const Vec3* const t = particles_.torque.data();
  const double* const m = particles_.mass.data();
  const double* const inertia = particles_.inertia.data();
  const std::int32_t* const body = particles_.body.data();
  const RigidBody* const bodies = bodies_.data();
  const long long n = static_cast<long long>(particles_.size());
#pragma omp parallel for schedule(static) num_threads(team_size_.team()) if (n >= 512)
  for (long long i = 0; i < n; ++i) {
    if (body[i] >= 0) {
      v[i] = bodies[body[i]].velocity;
      continue;
    }
    v[i] += (h / m[i]) * f[i];
    w[i] += (h / inertia[i]) * t[i];
  }
}

void World::wrap_free_particles() {
  const Box& box = params_.box;
  Particles& p = particles_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] >= 0) continue;
    box.wrap(p.position[i], p.image[i]);
  }
}

// Member k of body b: x = wrap(X + offset) (its image counter from the wrap), v = V, w = 0.
void World::place_member(const RigidBody& b, std::size_t k) {
  Particles& p = particles_;
  const std::int32_t i = b.members[k];
  Vec3 x = b.position + b.member_offsets[k];
  std::array<std::int32_t, 3> image{0, 0, 0};
  params_.box.wrap(x, image);
  p.position[i] = x;
  p.image[i] = image;
  p.velocity[i] = b.velocity;
  p.angular_velocity[i].setZero();
}

void World::place_members() {
  for (const RigidBody& b : bodies_) {
    for (std::size_t k = 0; k < b.members.size(); ++k) place_member(b, k);
  }
}

void World::rebuild_neighbors() {
  history_.keep_for_hand_over(neighbors_);
  neighbors_.build(particles_, params_.box, params_.skin, team_size_.team());
  history_.hand_over(neighbors_, team_size_.team());
  const std::size_t pairs = neighbors_.pair_count();
  pair_force_.resize(pairs);
  pair_torque_i_.resize(pairs);
  pair_torque_j_.resize(pairs);
  force_split_.invalidate();
  pair_scalars_.resize(pairs);
  touching_pairs_.resize(pairs);
  wall_force_.resize(particles_.size() * walls_.size());
  wall_torque_.resize(particles_.size() * walls_.size());
}

}  // namespace gsx::dem

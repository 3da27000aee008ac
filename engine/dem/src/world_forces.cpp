// Contact forces: one pass over the pairs of the neighbour list into a per-pair array, then one
// pass over the particles that gathers each particle's contacts in ascending partner id, adds
// its wall contacts (in wall order) and gravity. Both passes are parallel and the result does
// not depend on the thread count or on the list (pairs out of contact contribute nothing).
#include <cmath>

#include "gsx/dem/hertz_history.hpp"
#include "gsx/dem/world.hpp"

namespace gsx::dem {
namespace {

// m* of a contact; a member of a rigid body counts as infinitely heavy (as a frozen partner in
// LIGGGHTS), so a grain touching a plate has m* = m_grain.
inline double contact_mass(double mi, double mj, bool i_free, bool j_free) {
  if (i_free == j_free) return equivalent_mass(mi, mj);
  return i_free ? mi : mj;
}

}  // namespace

void World::compute_forces(bool update_history) {
  const Particles& p = particles_;
  const Box& box = params_.box;
  const double dt = params_.timestep;
  const int nm = materials_.size();
  const std::int32_t* first = neighbors_.first().data();
  const std::int32_t* second = neighbors_.second().data();
  const long long pairs = static_cast<long long>(neighbors_.pair_count());
  const bool parallel = p.size() >= 512;

#pragma omp parallel for schedule(static) num_threads(threads_) if (parallel)
  for (long long q = 0; q < pairs; ++q) {
    const std::int32_t i = first[q];
    const std::int32_t j = second[q];
    const Vec3 d = box.minimum_image(p.position[i] - p.position[j]);
    const double rsum = p.radius[i] + p.radius[j];
    const double dist2 = d.squaredNorm();
    if (dist2 >= rsum * rsum) {
      if (pair_touching_[q]) {
        pair_touching_[q] = 0;
        pair_xi_[q].setZero();
      }
      continue;
    }
    const double dist = std::sqrt(dist2);
    ContactKinematics c;
    c.normal = d * (1.0 / dist);
    c.overlap = rsum - dist;
    const double ai = p.radius[i] - 0.5 * c.overlap;
    const double aj = p.radius[j] - 0.5 * c.overlap;
    c.velocity = p.velocity[i] - p.velocity[j];
    c.spin_velocity = c.normal.cross(ai * p.angular_velocity[i] + aj * p.angular_velocity[j]);
    c.radius = equivalent_radius(p.radius[i], p.radius[j]);
    c.mass = contact_mass(p.mass[i], p.mass[j], p.body[i] < 0, p.body[j] < 0);
    const HertzHistoryParams& params = pair_params_[p.material[i] * nm + p.material[j]];
    const ContactForce f = evaluate_hertz_history(params, c, dt, update_history, pair_xi_[q]);
    pair_touching_[q] = 1;
    const Vec3 arm = c.normal.cross(f.tangential);
    pair_result_[q] = {f.force, -ai * arm, -aj * arm};
    pair_scalars_[q] = {c.overlap, f.normal, f.tangential.squaredNorm()};
  }

  const std::int32_t* inc_begin = neighbors_.incidence_begin().data();
  const std::int32_t* inc = neighbors_.incidence().data();
  const long long n = static_cast<long long>(p.size());
  const std::size_t nw = walls_.size();
  Particles& out = particles_;
#pragma omp parallel for schedule(static) num_threads(threads_) if (parallel)
  for (long long i = 0; i < n; ++i) {
    Vec3 force = Vec3::Zero();
    Vec3 torque = Vec3::Zero();
    Vec3 from_free = Vec3::Zero();
    const bool member = p.body[i] >= 0;
    for (std::int32_t s = inc_begin[i]; s < inc_begin[i + 1]; ++s) {
      const std::int32_t q = inc[s];
      if (!pair_touching_[q]) continue;
      const PairResult& r = pair_result_[q];
      std::int32_t partner;
      if (first[q] == i) {
        force += r.force;
        torque += r.torque_i;
        partner = second[q];
        if (member && p.body[partner] < 0) from_free += r.force;
      } else {
        force -= r.force;
        torque += r.torque_j;
        partner = first[q];
        if (member && p.body[partner] < 0) from_free -= r.force;
      }
    }
    for (std::size_t k = 0; k < nw; ++k) {
      const std::size_t slot = static_cast<std::size_t>(i) * nw + k;
      const Wall& w = walls_[k];
      const double gap = (p.position[i] - w.point).dot(w.normal);
      if (gap >= p.radius[i]) {
        if (wall_touching_[slot]) {
          wall_touching_[slot] = 0;
          wall_xi_[slot].setZero();
        }
        continue;
      }
      ContactKinematics c;
      c.normal = w.normal;
      c.overlap = p.radius[i] - gap;
      const double ai = p.radius[i] - 0.5 * c.overlap;
      c.velocity = p.velocity[i];
      c.spin_velocity = c.normal.cross(ai * p.angular_velocity[i]);
      c.radius = p.radius[i];
      c.mass = p.mass[i];
      const HertzHistoryParams& params = wall_params_[k * nm + p.material[i]];
      const ContactForce f = evaluate_hertz_history(params, c, dt, update_history, wall_xi_[slot]);
      wall_touching_[slot] = 1;
      wall_scalars_[slot] = {c.overlap, f.normal, f.tangential.squaredNorm()};
      wall_force_[slot] = f.force;
      force += f.force;
      torque -= ai * c.normal.cross(f.tangential);
    }
    if (!member) force += p.mass[i] * params_.gravity;
    out.force[i] = force;
    out.torque[i] = torque;
    if (member) force_from_free_[i] = from_free;
  }
  sum_body_forces();
}

void World::sum_body_forces() {
  for (RigidBody& b : bodies_) {
    Vec3 total = Vec3::Zero();
    Vec3 from_free = Vec3::Zero();
    for (std::int32_t m : b.members) {
      total += particles_.force[m];
      from_free += force_from_free_[m];
    }
    b.contact_force = total;
    b.contact_force_from_free = from_free;
  }
}

}  // namespace gsx::dem

// Contact forces: one pass over the pairs of the neighbour list into a per-pair array, then one
// pass over the particles that gathers each particle's contacts in ascending partner id, adds
// its wall contacts (in wall order) and gravity. Both passes are parallel and the result does
// not depend on the thread count or on the list (pairs out of contact contribute nothing).
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "contact_batch.hpp"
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
  // Raw pointers, hoisted: the byte stores to the touching flags could otherwise alias the
  // vectors' own pointers and force reloads in the inner loops.
  const Box box = params_.box;
  const double dt = params_.timestep;
  const Vec3 gravity = params_.gravity;
  const int nm = materials_.size();
  const std::int32_t* const first = neighbors_.first().data();
  const std::int32_t* const second = neighbors_.second().data();
  const long long pairs = static_cast<long long>(neighbors_.pair_count());
  const Vec3* const position = particles_.position.data();
  const Vec3* const velocity = particles_.velocity.data();
  const Vec3* const spin = particles_.angular_velocity.data();
  const double* const radius = particles_.radius.data();
  const double* const mass = particles_.mass.data();
  const std::int32_t* const material = particles_.material.data();
  const std::int32_t* const body = particles_.body.data();
  const HertzHistoryParams* const params = pair_params_.data();
  const HertzHistoryParams* const wall_params = wall_params_.data();
  Vec3* const xi = pair_xi_.data();
  std::uint8_t* const touching = pair_touching_.data();
  const std::int32_t* const slot_first = neighbors_.slot_of_first().data();
  const std::int32_t* const slot_second = neighbors_.slot_of_second().data();
  Vec3* const slot_force = slot_force_.data();
  Vec3* const slot_torque = slot_torque_.data();
  ContactScalars* const scalars = pair_scalars_.data();
  const bool parallel = particles_.size() >= 512;

  std::int32_t* const touching_now = touching_pairs_.data();

  // Each thread takes one contiguous block of pairs: first it lists the pairs in contact (a
  // branch-free append, since which pairs of the list touch is unpredictable), then evaluates
  // only those, in vectorised batches (contact_batch.hpp).
#pragma omp parallel num_threads(threads_) if (parallel)
  {
    const long long team = omp_get_num_threads();
    const long long member = omp_get_thread_num();
    const long long lo = pairs * member / team;
    const long long hi = pairs * (member + 1) / team;
    long long listed = lo;
    for (long long q = lo; q < hi; ++q) {
      const std::int32_t i = first[q];
      const std::int32_t j = second[q];
      const double rsum = radius[i] + radius[j];
      const bool in_contact =
          box.minimum_image(position[i] - position[j]).squaredNorm() < rsum * rsum;
      // A contact just ended: rare, so one well-predicted branch (bitwise &, not &&, which
      // would branch on in_contact first).
      if ((touching[q] != 0) & !in_contact) {
        touching[q] = 0;
        xi[q].setZero();
        slot_force[slot_first[q]].setZero();
        slot_torque[slot_first[q]].setZero();
        slot_force[slot_second[q]].setZero();
        slot_torque[slot_second[q]].setZero();
      }
      touching_now[listed] = static_cast<std::int32_t>(q);
      listed += in_contact;
    }
    // Batches of touching pairs; the last one is padded by repeating its final pair.
    detail::ContactBatch batch;
    for (long long k = lo; k < listed; k += detail::kContactBatch) {
      const int valid = static_cast<int>(std::min<long long>(detail::kContactBatch, listed - k));
      for (int l = 0; l < detail::kContactBatch; ++l) {
        const std::int32_t q = touching_now[k + std::min(l, valid - 1)];
        const std::int32_t i = first[q];
        const std::int32_t j = second[q];
        const Vec3 d = box.minimum_image(position[i] - position[j]);
        const HertzHistoryParams& p = params[material[i] * nm + material[j]];
        for (int a = 0; a < 3; ++a) {
          batch.d[a][l] = d[a];
          batch.velocity[a][l] = velocity[i][a] - velocity[j][a];
          batch.spin_i[a][l] = spin[i][a];
          batch.spin_j[a][l] = spin[j][a];
          batch.xi[a][l] = xi[q][a];
        }
        batch.radius_i[l] = radius[i];
        batch.radius_j[l] = radius[j];
        batch.mass[l] = contact_mass(mass[i], mass[j], body[i] < 0, body[j] < 0);
        batch.youngs[l] = p.youngs_modulus;
        batch.shear[l] = p.shear_modulus;
        batch.damping[l] = p.damping_prefactor;
        batch.friction[l] = p.friction;
        batch.damping_ratio[l] = p.tangential_damping_ratio;
      }
      detail::evaluate_contact_batch(batch, dt, update_history);
      for (int l = 0; l < valid; ++l) {
        const std::int32_t q = touching_now[k + l];
        const std::int32_t to_i = slot_first[q];
        const std::int32_t to_j = slot_second[q];
        for (int a = 0; a < 3; ++a) {
          xi[q][a] = batch.xi[a][l];
          slot_force[to_i][a] = batch.force[a][l];
          slot_force[to_j][a] = -batch.force[a][l];
          slot_torque[to_i][a] = batch.torque_i[a][l];
          slot_torque[to_j][a] = batch.torque_j[a][l];
        }
        touching[q] = 1;
        scalars[q] = {batch.overlap[l], batch.normal_force[l], batch.tangential_force2[l]};
      }
    }
  }

  const std::int32_t* const inc_begin = neighbors_.incidence_begin().data();
  const std::int32_t* const partner = neighbors_.incidence_partner().data();
  const long long n = static_cast<long long>(particles_.size());
  const std::size_t nw = walls_.size();
  const Wall* const walls = walls_.data();
  Vec3* const wall_xi = wall_xi_.data();
  std::uint8_t* const wall_touching = wall_touching_.data();
  ContactScalars* const wall_scalars = wall_scalars_.data();
  Vec3* const wall_force = wall_force_.data();
  Vec3* const force_out = particles_.force.data();
  Vec3* const torque_out = particles_.torque.data();
  Vec3* const from_free_out = force_from_free_.data();
#pragma omp parallel for schedule(static) num_threads(threads_) if (parallel)
  for (long long i = 0; i < n; ++i) {
    Vec3 force = Vec3::Zero();
    Vec3 torque = Vec3::Zero();
    Vec3 from_free = Vec3::Zero();
    const bool member = body[i] >= 0;
    // Contiguous slots in ascending partner id; slots of pairs out of contact hold +0, which
    // leaves the sums' bits unchanged (they start at +0 and never become -0).
    for (std::int32_t s = inc_begin[i]; s < inc_begin[i + 1]; ++s) {
      force += slot_force[s];
      torque += slot_torque[s];
    }
    if (member) {
      for (std::int32_t s = inc_begin[i]; s < inc_begin[i + 1]; ++s) {
        if (body[partner[s]] < 0) from_free += slot_force[s];
      }
    }
    for (std::size_t k = 0; k < nw; ++k) {
      const std::size_t slot = static_cast<std::size_t>(i) * nw + k;
      const Wall& w = walls[k];
      const double gap = (position[i] - w.point).dot(w.normal);
      if (gap >= radius[i]) {
        if (wall_touching[slot]) {
          wall_touching[slot] = 0;
          wall_xi[slot].setZero();
        }
        continue;
      }
      ContactKinematics c;
      c.normal = w.normal;
      c.overlap = radius[i] - gap;
      const double ai = radius[i] - 0.5 * c.overlap;
      c.velocity = velocity[i];
      c.spin_velocity = c.normal.cross(ai * spin[i]);
      c.radius = radius[i];
      c.mass = mass[i];
      const ContactForce f = evaluate_hertz_history(wall_params[k * nm + material[i]], c, dt,
                                                    update_history, wall_xi[slot]);
      wall_touching[slot] = 1;
      wall_scalars[slot] = {c.overlap, f.normal, f.tangential.squaredNorm()};
      wall_force[slot] = f.force;
      force += f.force;
      torque -= ai * c.normal.cross(f.tangential);
    }
    if (!member) force += mass[i] * gravity;
    force_out[i] = force;
    torque_out[i] = torque;
    if (member) from_free_out[i] = from_free;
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

// Contact forces: each thread evaluates the touching pairs and wall contacts of its evaluation
// block of particles into per-pair and per-wall-slot arrays; after a barrier it sums its sum
// block's contacts in ascending partner id, their wall contacts in wall order, and gravity
// (force_split.hpp places the blocks). The result does not depend on the thread count, on the
// blocks or on the list (pairs out of contact contribute nothing).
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
  const PeriodicImage minimum_image(params_.box);
  const double dt = params_.timestep;
  const Vec3 gravity = params_.gravity;
  const int nm = materials_.size();
  const std::int32_t* const first = neighbors_.first().data();
  const std::int32_t* const second = neighbors_.second().data();
  const std::int32_t* const pair_begin = neighbors_.pair_begin().data();
  const Vec3* const position = particles_.position.data();
  const Vec3* const velocity = particles_.velocity.data();
  const Vec3* const spin = particles_.angular_velocity.data();
  const double* const radius = particles_.radius.data();
  const double* const mass = particles_.mass.data();
  const std::int32_t* const material = particles_.material.data();
  const std::int32_t* const body = particles_.body.data();
  const HertzHistoryParams* const params = pair_params_.data();
  const HertzHistoryParams* const wall_params = wall_params_.data();
  Vec3* const xi = history_.pair_xi();
  std::uint8_t* const touching = history_.pair_touching();
  Vec3* const pair_force = pair_force_.data();
  Vec3* const pair_torque_i = pair_torque_i_.data();
  Vec3* const pair_torque_j = pair_torque_j_.data();
  ContactScalars* const scalars = pair_scalars_.data();
  std::int32_t* const touching_now = touching_pairs_.data();
  const std::size_t nw = walls_.size();
  const Wall* const walls = walls_.data();
  Vec3* const wall_xi = history_.wall_xi();
  std::uint8_t* const wall_touching = history_.wall_touching();
  ContactScalars* const wall_scalars = wall_scalars_.data();
  Vec3* const wall_force = wall_force_.data();
  Vec3* const wall_torque = wall_torque_.data();
  Vec3* const force_out = particles_.force.data();
  Vec3* const torque_out = particles_.torque.data();
  Vec3* const from_free_out = force_from_free_.data();
  const bool parallel = particles_.size() >= 512;

#pragma omp parallel num_threads(team_size_.team()) if (parallel)
  {
    const int team = omp_get_num_threads();
    const int member = omp_get_thread_num();
#pragma omp single
    {
      if (force_split_.due(team)) force_split_.split(neighbors_, team);
      eval_listed_.resize(static_cast<std::size_t>(team));
    }
    const double eval_start = omp_get_wtime();
    {
      // 1. Evaluation. List the pairs in contact without a branch per pair (which pairs of the
      // list touch is unpredictable), then evaluate only those, in vectorised batches
      // (contact_batch.hpp).
      const auto a = static_cast<long long>(force_split_.eval_begin(member));
      const auto b = static_cast<long long>(force_split_.eval_end(member));
      const long long lo = pair_begin[a];
      const long long hi = pair_begin[b];
      long long listed = lo;
      for (long long q = lo; q < hi; ++q) {
        const std::int32_t i = first[q];
        const std::int32_t j = second[q];
        const double rsum = radius[i] + radius[j];
        const bool in_contact =
            minimum_image(position[i] - position[j]).squaredNorm() < rsum * rsum;
        // A contact just ended: rare, so one well-predicted branch (bitwise &, not &&, which
        // would branch on in_contact first).
        if ((touching[q] != 0) & !in_contact) {
          touching[q] = 0;
          xi[q].setZero();
        }
        touching_now[listed] = static_cast<std::int32_t>(q);
        listed += in_contact;
      }
      eval_listed_[static_cast<std::size_t>(member)] = listed;
      // Batches of touching pairs; the last one is padded by repeating its final pair.
      detail::ContactBatch batch;
      for (long long k = lo; k < listed; k += detail::kContactBatch) {
        const int valid = static_cast<int>(std::min<long long>(detail::kContactBatch, listed - k));
        for (int l = 0; l < detail::kContactBatch; ++l) {
          const std::int32_t q = touching_now[k + std::min(l, valid - 1)];
          const std::int32_t i = first[q];
          const std::int32_t j = second[q];
          const Vec3 d = minimum_image(position[i] - position[j]);
          const HertzHistoryParams& p = params[material[i] * nm + material[j]];
          for (int c = 0; c < 3; ++c) {
            batch.d[c][l] = d[c];
            batch.velocity[c][l] = velocity[i][c] - velocity[j][c];
            batch.spin_i[c][l] = spin[i][c];
            batch.spin_j[c][l] = spin[j][c];
            batch.xi[c][l] = xi[q][c];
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
          for (int c = 0; c < 3; ++c) {
            xi[q][c] = batch.xi[c][l];
            pair_force[q][c] = batch.force[c][l];
            pair_torque_i[q][c] = batch.torque_i[c][l];
            pair_torque_j[q][c] = batch.torque_j[c][l];
          }
          touching[q] = 1;
          scalars[q] = {batch.overlap[l], batch.normal_force[l], batch.tangential_force2[l]};
        }
      }

      // The block's wall contacts, into their slots.
      for (long long i = a; i < b; ++i) {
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
          wall_torque[slot] = -(ai * c.normal.cross(f.tangential));
        }
      }
    }
    const double eval_end = omp_get_wtime();
#pragma omp barrier
    const double sum_start = omp_get_wtime();
    {
      // 2. Sums, in ascending partner id, which makes the bits independent of the thread count
      // and the blocks: first the incoming pairs (ascending), then the block's touching pairs in
      // list order, which for a particle k runs through the pairs (a, k) by ascending a before
      // the pairs (k, b) by ascending b. A pair's force on j is minus its force on i.
      const auto a = static_cast<long long>(force_split_.sum_begin(member));
      const auto b = static_cast<long long>(force_split_.sum_end(member));
      for (long long k = a; k < b; ++k) {
        force_out[k].setZero();
        torque_out[k].setZero();
        from_free_out[k].setZero();
      }
      const auto add_to_second = [&](std::int32_t q) {
        const std::int32_t i = first[q];
        const std::int32_t j = second[q];
        force_out[j] -= pair_force[q];
        torque_out[j] += pair_torque_j[q];
        if ((body[j] >= 0) & (body[i] < 0)) from_free_out[j] -= pair_force[q];
      };
      for (const std::int32_t q : force_split_.incoming(member)) {
        if (touching[q]) add_to_second(q);
      }
      // The block's touching pairs are in the touching lists of the evaluation blocks that
      // overlap it: those entries of each list (ascending) whose pair lies in the block's range.
      for (int t = 0; t < team; ++t) {
        const auto from = std::max(a, static_cast<long long>(force_split_.eval_begin(t)));
        const auto to = std::min(b, static_cast<long long>(force_split_.eval_end(t)));
        if (from >= to) continue;
        const std::int32_t* const list_begin =
            touching_now + pair_begin[force_split_.eval_begin(t)];
        const std::int32_t* const list_end =
            touching_now + eval_listed_[static_cast<std::size_t>(t)];
        const std::int32_t* const own_begin =
            std::lower_bound(list_begin, list_end, pair_begin[from]);
        const std::int32_t* const own_end = std::lower_bound(own_begin, list_end, pair_begin[to]);
        for (const std::int32_t* it = own_begin; it != own_end; ++it) {
          const std::int32_t q = *it;
          const std::int32_t i = first[q];
          const std::int32_t j = second[q];
          force_out[i] += pair_force[q];
          torque_out[i] += pair_torque_i[q];
          if ((body[i] >= 0) & (body[j] < 0)) from_free_out[i] += pair_force[q];
          // A particle of a later block sums this pair as incoming.
          if (j < b) add_to_second(q);
        }
      }
      // Wall contacts in wall order, then gravity.
      for (long long i = a; i < b; ++i) {
        for (std::size_t k = 0; k < nw; ++k) {
          const std::size_t slot = static_cast<std::size_t>(i) * nw + k;
          if (!wall_touching[slot]) continue;
          force_out[i] += wall_force[slot];
          torque_out[i] += wall_torque[slot];
        }
        if (body[i] < 0) force_out[i] += mass[i] * gravity;
      }
    }
    force_split_.record(member, eval_end - eval_start, omp_get_wtime() - sum_start);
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

#pragma once
// The contact law of hertz_history.hpp (the paper's eqs. (3)-(8), its contact_law) for
// kContactBatch particle pairs at once: each lane computes its pair's geometry and runs the law.
// The pairs' data sit in lane arrays and every step is branch-free, so the compiler evaluates all
// lanes with vector instructions: the square roots and divisions of one contact then overlap with
// those of the others instead of forming one long dependency chain. Every lane runs the same
// instructions, so a contact's result does not depend on which batch (or thread) it falls in;
// callers pad a short batch by repeating a contact.
#include <cmath>

#include "gsx/dem/hertz_history.hpp"

namespace gsx::dem::detail {

inline constexpr int kContactBatch = 8;

struct ContactBatch {
  using Lanes = double[kContactBatch];
  // In: the pair (i, j) as the scalar law sees it.
  Lanes d[3];                                             // x_i - x_j (minimum image)
  Lanes radius_i, radius_j;                               // r_i, r_j
  Lanes velocity[3];                                      // v_i - v_j
  Lanes spin_i[3], spin_j[3];                             // omega_i, omega_j
  Lanes mass;                                             // m*
  Lanes youngs, shear, damping, friction, damping_ratio;  // HertzHistoryParams
  Lanes xi[3];                                            // tangential history (in/out)
  // Out.
  Lanes force[3];                                  // on i (normal + tangential); -force on j
  Lanes torque_i[3];                               // on i
  Lanes torque_j[3];                               // on j
  Lanes overlap, normal_force, tangential_force2;  // delta, signed F_n, |F_t|^2
};

// Evaluates every lane of `b` (all lanes must hold a touching pair: |d| < r_i + r_j).
inline void evaluate_contact_batch(ContactBatch& b, double dt, bool update_history) {
#pragma omp simd
  for (int l = 0; l < kContactBatch; ++l) {
    const double dx = b.d[0][l], dy = b.d[1][l], dz = b.d[2][l];
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double inv = 1.0 / dist;
    const double nx = dx * inv, ny = dy * inv, nz = dz * inv;  // from j towards i
    const double ri = b.radius_i[l], rj = b.radius_j[l];
    const double overlap = ri + rj - dist;
    // Lever arms to the contact point (LIGGGHTS' cri, crj).
    const double ai = ri - 0.5 * overlap;
    const double aj = rj - 0.5 * overlap;
    // Contact-point velocity from rotation: n x (a_i w_i + a_j w_j).
    const double sx = ai * b.spin_i[0][l] + aj * b.spin_j[0][l];
    const double sy = ai * b.spin_i[1][l] + aj * b.spin_j[1][l];
    const double sz = ai * b.spin_i[2][l] + aj * b.spin_j[2][l];
    const double r_eff = ri * rj / (ri + rj);  // R*
    const ContactLawResult r =
        contact_law(b.youngs[l], b.shear[l], b.damping[l], b.friction[l], b.damping_ratio[l], nx,
                    ny, nz, overlap, b.velocity[0][l], b.velocity[1][l], b.velocity[2][l],
                    ny * sz - nz * sy, nz * sx - nx * sz, nx * sy - ny * sx, r_eff, b.mass[l], dt,
                    update_history, b.xi[0][l], b.xi[1][l], b.xi[2][l]);
    const double ftx = r.tangential[0], fty = r.tangential[1], ftz = r.tangential[2];
    const double fn = r.normal;
    b.force[0][l] = r.force[0];
    b.force[1][l] = r.force[1];
    b.force[2][l] = r.force[2];
    // Torques: -a (n x F_t) on each particle.
    const double armx = ny * ftz - nz * fty;
    const double army = nz * ftx - nx * ftz;
    const double armz = nx * fty - ny * ftx;
    b.torque_i[0][l] = -ai * armx;
    b.torque_i[1][l] = -ai * army;
    b.torque_i[2][l] = -ai * armz;
    b.torque_j[0][l] = -aj * armx;
    b.torque_j[1][l] = -aj * army;
    b.torque_j[2][l] = -aj * armz;
    b.overlap[l] = overlap;
    b.normal_force[l] = fn;
    b.tangential_force2[l] = ftx * ftx + fty * fty + ftz * ftz;
  }
}

}  // namespace gsx::dem::detail

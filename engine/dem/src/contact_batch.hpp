#pragma once
// The contact law of hertz_history.hpp (the paper's eqs. (3)-(8)) for kContactBatch particle
// pairs at once. The pairs' data sit in lane arrays and every step is branch-free, so the
// compiler evaluates all lanes with vector instructions: the square roots and divisions of one
// contact then overlap with those of the others instead of forming one long dependency chain.
// Every lane runs the same instructions, so a contact's result does not depend on which batch
// (or thread) it falls in; callers pad a short batch by repeating a contact.
#include <cmath>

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
    const double vx = b.velocity[0][l], vy = b.velocity[1][l], vz = b.velocity[2][l];
    const double vn = vx * nx + vy * ny + vz * nz;
    // Contact-point velocity from rotation: n x (a_i w_i + a_j w_j).
    const double sx = ai * b.spin_i[0][l] + aj * b.spin_j[0][l];
    const double sy = ai * b.spin_i[1][l] + aj * b.spin_j[1][l];
    const double sz = ai * b.spin_i[2][l] + aj * b.spin_j[2][l];
    const double vtx = vx - vn * nx + (ny * sz - nz * sy);
    const double vty = vy - vn * ny + (nz * sx - nx * sz);
    const double vtz = vz - vn * nz + (nx * sy - ny * sx);
    const double r_eff = ri * rj / (ri + rj);  // R*
    const double sqrt_rd = std::sqrt(r_eff * overlap);
    const double kn = (4.0 / 3.0) * b.youngs[l] * sqrt_rd;                                // eq. (5)
    const double kt = 8.0 * b.shear[l] * sqrt_rd;                                         // eq. (6)
    const double cn = b.damping[l] * std::sqrt(2.0 * b.youngs[l] * sqrt_rd * b.mass[l]);  // (7)
    const double fn = kn * overlap - cn * vn;                                             // eq. (3)
    // Tangential spring (eq. 4): history grows by v_t dt and stays in the tangent plane.
    double xx = b.xi[0][l], xy = b.xi[1][l], xz = b.xi[2][l];
    if (update_history) {
      xx += vtx * dt;
      xy += vty * dt;
      xz += vtz * dt;
      const double along = xx * nx + xy * ny + xz * nz;
      xx -= along * nx;
      xy -= along * ny;
      xz -= along * nz;
    }
    const double spring2 = kt * kt * (xx * xx + xy * xy + xz * xz);
    const double cap = b.friction[l] * std::abs(fn);
    // Coulomb cap: a sliding contact's spring is truncated to mu |F_n| and undamped.
    const bool sliding = spring2 > cap * cap;
    const double scale = sliding ? cap / std::sqrt(spring2) : 1.0;
    const double ct = sliding ? 0.0 : b.damping_ratio[l] * cn;  // eq. (8) while sticking
    double ftx = -kt * xx * scale - ct * vtx;
    double fty = -kt * xy * scale - ct * vty;
    double ftz = -kt * xz * scale - ct * vtz;
    xx = sliding ? -ftx / kt : xx;
    xy = sliding ? -fty / kt : xy;
    xz = sliding ? -ftz / kt : xz;
    // Friction 0 means no tangential force and no history at all.
    const bool frictionless = b.friction[l] == 0.0;
    ftx = frictionless ? 0.0 : ftx;
    fty = frictionless ? 0.0 : fty;
    ftz = frictionless ? 0.0 : ftz;
    b.xi[0][l] = frictionless ? 0.0 : xx;
    b.xi[1][l] = frictionless ? 0.0 : xy;
    b.xi[2][l] = frictionless ? 0.0 : xz;
    b.force[0][l] = fn * nx + ftx;
    b.force[1][l] = fn * ny + fty;
    b.force[2][l] = fn * nz + ftz;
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

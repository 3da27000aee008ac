#pragma once
// The contact law: the paper's eqs. (3)-(8), which are LIGGGHTS' `model hertz tangential history`,
// written once (contact_law) for grain pairs and walls alike. Stateless; the loops over contacts
// live in World only.
//
//   F_n = k_n delta - c_n v_n                 (eq. 3; v_n < 0 approaching; may turn attractive
//                                              at the end of a damped contact, as LIGGGHTS)
//   k_n = 4/3 Y* sqrt(R* delta)               (eq. 5)
//   k_t = 8 G* sqrt(R* delta)                 (eq. 6)
//   c_n = A sqrt(2 Y* m* sqrt(R* delta))      (eq. 7, A = damping_prefactor(e))
//   c_t = A sqrt(8 G* m* sqrt(R* delta))      (eq. 8)
//   xi += v_t dt, then xi -= (xi . n) n       (history projected onto the current tangent plane)
//   F_t = -k_t xi - c_t v_t                   (eq. 4) if k_t |xi| <= mu |F_n|,
//   else F_t = -mu |F_n| xi / |xi|, xi = -F_t / k_t  (sliding: spring truncated, no damping)
#include <cmath>

#include "gsx/dem/equivalent_properties.hpp"
#include "gsx/dem/types.hpp"

namespace gsx::dem {

// Geometry and kinematics of one contact, seen from particle i.
struct ContactKinematics {
  Vec3 normal;         // unit vector from the partner towards particle i
  double overlap = 0;  // delta > 0
  Vec3 velocity;       // v_i - v_j (translation only)
  Vec3 spin_velocity;  // n x (a_i w_i + a_j w_j): the rotational part of the contact-point
                       // velocity, with lever arms a = r - delta/2 (LIGGGHTS' cri, crj)
  double radius = 0;   // R*
  double mass = 0;     // m*
};

struct ContactForce {
  Vec3 force;            // total contact force on particle i (normal + tangential)
  Vec3 tangential;       // tangential part of force
  double normal = 0;     // signed F_n (positive = repulsive), including damping
  double kn = 0;         // k_n (eq. 5)
  double kt = 0;         // k_t (eq. 6)
  bool sliding = false;  // Coulomb cap active
};

// The law on plain numbers, for one contact: the one body of the contact law, inlined both into
// the vectorised pair batches (src/contact_batch.hpp, one lane each) and into the scalar
// evaluator below (walls), so pairs and walls run the same instructions. Inputs are seen from
// particle i: unit normal n from the partner towards i, overlap delta, relative velocity
// v = v_i - v_j, the rotational part of the contact-point velocity s = n x (a_i w_i + a_j w_j),
// R*, m*. `x` is the tangential history (in/out).
struct ContactLawResult {
  double force[3];       // on i, normal + tangential
  double tangential[3];  // tangential part
  double normal;         // signed F_n (positive = repulsive), including damping
  double kn, kt;         // eqs. (5), (6)
  bool sliding;          // Coulomb cap active
};

[[gnu::always_inline]] inline ContactLawResult contact_law(
    double youngs, double shear, double damping, double friction, double damping_ratio, double nx,
    double ny, double nz, double overlap, double vx, double vy, double vz, double sx, double sy,
    double sz, double r_eff, double mass, double dt, bool update_history, double& xx, double& xy,
    double& xz) {
  const double vn = vx * nx + vy * ny + vz * nz;
  const double vtx = vx - vn * nx + sx;
  const double vty = vy - vn * ny + sy;
  const double vtz = vz - vn * nz + sz;
  const double sqrt_rd = std::sqrt(r_eff * overlap);
  const double kn = (4.0 / 3.0) * youngs * sqrt_rd;                      // eq. (5)
  const double kt = 8.0 * shear * sqrt_rd;                               // eq. (6)
  const double cn = damping * std::sqrt(2.0 * youngs * sqrt_rd * mass);  // eq. (7)
  const double fn = kn * overlap - cn * vn;                              // eq. (3)
  // Tangential spring (eq. 4): history grows by v_t dt and stays in the tangent plane.
  double hx = xx, hy = xy, hz = xz;
  if (update_history) {
    hx += vtx * dt;
    hy += vty * dt;
    hz += vtz * dt;
    const double along = hx * nx + hy * ny + hz * nz;
    hx -= along * nx;
    hy -= along * ny;
    hz -= along * nz;
  }
  const double spring2 = kt * kt * (hx * hx + hy * hy + hz * hz);
  const double cap = friction * std::abs(fn);
  // Coulomb cap: a sliding contact's spring is truncated to mu |F_n| and undamped.
  const bool sliding = spring2 > cap * cap;
  const double scale = sliding ? cap / std::sqrt(spring2) : 1.0;
  const double ct = sliding ? 0.0 : damping_ratio * cn;  // eq. (8) while sticking
  double ftx = -kt * hx * scale - ct * vtx;
  double fty = -kt * hy * scale - ct * vty;
  double ftz = -kt * hz * scale - ct * vtz;
  hx = sliding ? -ftx / kt : hx;
  hy = sliding ? -fty / kt : hy;
  hz = sliding ? -ftz / kt : hz;
  // Friction 0 means no tangential force and no history at all.
  const bool frictionless = friction == 0.0;
  ftx = frictionless ? 0.0 : ftx;
  fty = frictionless ? 0.0 : fty;
  ftz = frictionless ? 0.0 : ftz;
  xx = frictionless ? 0.0 : hx;
  xy = frictionless ? 0.0 : hy;
  xz = frictionless ? 0.0 : hz;
  return {{fn * nx + ftx, fn * ny + fty, fn * nz + ftz},
          {ftx, fty, ftz},
          fn,
          kn,
          kt,
          sliding && !frictionless};
}

// Evaluates one contact given as vectors (the walls' loop, tests). `xi` is the tangential
// history (in/out); it is incremented by v_t dt when update_history is true (false only for the
// force evaluation at set-up, as LIGGGHTS).
[[gnu::always_inline]] inline ContactForce evaluate_hertz_history(const HertzHistoryParams& p,
                                                                  const ContactKinematics& c,
                                                                  double dt, bool update_history,
                                                                  Vec3& xi) {
  const Vec3& n = c.normal;
  const ContactLawResult r = contact_law(
      p.youngs_modulus, p.shear_modulus, p.damping_prefactor, p.friction,
      p.tangential_damping_ratio, n.x(), n.y(), n.z(), c.overlap, c.velocity.x(), c.velocity.y(),
      c.velocity.z(), c.spin_velocity.x(), c.spin_velocity.y(), c.spin_velocity.z(), c.radius,
      c.mass, dt, update_history, xi.x(), xi.y(), xi.z());
  ContactForce out;
  out.force = Vec3(r.force[0], r.force[1], r.force[2]);
  out.tangential = Vec3(r.tangential[0], r.tangential[1], r.tangential[2]);
  out.normal = r.normal;
  out.kn = r.kn;
  out.kt = r.kt;
  out.sliding = r.sliding;
  return out;
}

}  // namespace gsx::dem

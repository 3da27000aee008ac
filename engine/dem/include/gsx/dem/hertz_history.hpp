#pragma once
// The contact law: the paper's eqs. (3)-(8), which are LIGGGHTS' `model hertz tangential history`.
// A stateless evaluator over plain structs; the loops over contacts live in World only.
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

// Evaluates one contact. `xi` is the tangential history (in/out); it is incremented by v_t dt
// when update_history is true (false only for the force evaluation at set-up, as LIGGGHTS).
[[gnu::always_inline]] inline ContactForce evaluate_hertz_history(const HertzHistoryParams& p,
                                                                  const ContactKinematics& c,
                                                                  double dt, bool update_history,
                                                                  Vec3& xi) {
  ContactForce out;
  const Vec3& n = c.normal;
  const double vn = c.velocity.dot(n);
  const Vec3 vt = c.velocity - vn * n + c.spin_velocity;
  const double sqrt_rd = std::sqrt(c.radius * c.overlap);
  const double kn = (4.0 / 3.0) * p.youngs_modulus * sqrt_rd;
  const double kt = 8.0 * p.shear_modulus * sqrt_rd;
  // c = A sqrt(S m*) with S = 2 Y* sqrt(R* delta) (normal) or 8 G* sqrt(R* delta) (tangential).
  const double cn = p.damping_prefactor * std::sqrt(2.0 * p.youngs_modulus * sqrt_rd * c.mass);
  const double fn = kn * c.overlap - cn * vn;
  out.normal = fn;
  out.kn = kn;
  out.kt = kt;
  out.force = fn * n;
  if (p.friction == 0) {
    xi.setZero();
    out.tangential.setZero();
    return out;
  }
  if (update_history) {
    xi += vt * dt;
    xi -= xi.dot(n) * n;
  }
  Vec3 ft = -kt * xi;
  const double spring2 = kt * kt * xi.squaredNorm();
  const double cap = p.friction * std::abs(fn);
  if (spring2 > cap * cap) {
    out.sliding = true;
    // spring2 > 0 here since cap >= 0.
    ft *= cap / std::sqrt(spring2);
    xi = -ft / kt;
  } else {
    const double ct = p.tangential_damping_ratio * cn;  // = A sqrt(8 G* m* sqrt(R* delta))
    ft -= ct * vt;
  }
  out.tangential = ft;
  out.force += ft;
  return out;
}

}  // namespace gsx::dem

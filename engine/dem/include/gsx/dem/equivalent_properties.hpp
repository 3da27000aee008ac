#pragma once
// Equivalent properties of a contact, as the paper (Method, after eq. 8) and LIGGGHTS define
// them, and the per-material-pair parameters of the contact law.
#include <cmath>
#include <limits>

#include "gsx/dem/material.hpp"

namespace gsx::dem {

// 1/Y* = (1 - nu1^2)/Y1 + (1 - nu2^2)/Y2
double equivalent_youngs_modulus(const Material& a, const Material& b);
// 1/G* = 2(2 - nu1)(1 + nu1)/Y1 + 2(2 - nu2)(1 + nu2)/Y2
double equivalent_shear_modulus(const Material& a, const Material& b);
// 1/R* = 1/R1 + 1/R2; a wall partner (R2 = infinity) gives R* = R1.
inline double equivalent_radius(double r1, double r2) {
  return r1 * r2 / (r1 + r2);
}
// 1/m* = 1/m1 + 1/m2; a wall or rigid partner gives m* = m1.
inline double equivalent_mass(double m1, double m2) {
  return m1 * m2 / (m1 + m2);
}
// The prefactor of eqs. (7)-(8): -2 sqrt(5/6) ln(e) / sqrt(ln^2(e) + pi^2); 0 for e = 1.
double damping_prefactor(double restitution);

// What the contact law needs of a pair of materials, computed once per pair.
struct HertzHistoryParams {
  double youngs_modulus = 0;     // Y*
  double shear_modulus = 0;      // G*
  double damping_prefactor = 0;  // see damping_prefactor()
  double friction = 0;           // mu_c; 0 means no tangential force at all
  // c_t / c_n = sqrt(8 G* / (2 Y*)), the same for every contact of the pair (eqs. 7-8).
  double tangential_damping_ratio = 0;
};

HertzHistoryParams make_hertz_history_params(const Material& a, const Material& b,
                                             const PairCoefficients& pair);

}  // namespace gsx::dem

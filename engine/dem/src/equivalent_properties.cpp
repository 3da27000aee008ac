#include "gsx/dem/equivalent_properties.hpp"

#include <numbers>

namespace gsx::dem {

double equivalent_youngs_modulus(const Material& a, const Material& b) {
  const double inv = (1 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                     (1 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus;
  return 1 / inv;
}

double equivalent_shear_modulus(const Material& a, const Material& b) {
  const double inv = 2 * (2 - a.poisson_ratio) * (1 + a.poisson_ratio) / a.youngs_modulus +
                     2 * (2 - b.poisson_ratio) * (1 + b.poisson_ratio) / b.youngs_modulus;
  return 1 / inv;
}

double damping_prefactor(double restitution) {
  const double log_e = std::log(restitution);
  const double pi = std::numbers::pi;
  return -2 * std::sqrt(5.0 / 6.0) * log_e / std::sqrt(log_e * log_e + pi * pi);
}

HertzHistoryParams make_hertz_history_params(const Material& a, const Material& b,
                                             const PairCoefficients& pair) {
  HertzHistoryParams p;
  p.youngs_modulus = equivalent_youngs_modulus(a, b);
  p.shear_modulus = equivalent_shear_modulus(a, b);
  p.damping_prefactor = damping_prefactor(pair.restitution);
  p.friction = pair.friction;
  p.tangential_damping_ratio = std::sqrt(4.0 * p.shear_modulus / p.youngs_modulus);
  return p;
}

}  // namespace gsx::dem

#include "gsx/dem/timestep.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace gsx::dem {

double rayleigh_time(double radius, const Material& m) {
  const double shear_modulus = m.youngs_modulus / (2 * (1 + m.poisson_ratio));
  return std::numbers::pi * radius * std::sqrt(m.density / shear_modulus) /
         (0.1631 * m.poisson_ratio + 0.8766);
}

TimestepLimit timestep_limit(const Particles& particles, const MaterialTable& materials,
                             double fraction) {
  TimestepLimit limit;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double t = rayleigh_time(particles.radius[i], materials.material(particles.material[i]));
    if (limit.material < 0 || t < limit.rayleigh_time) {
      limit.rayleigh_time = t;
      limit.radius = particles.radius[i];
      limit.material = particles.material[i];
    }
  }
  limit.max_timestep = fraction * limit.rayleigh_time;
  return limit;
}

void check_timestep(double timestep, const TimestepLimit& limit, const MaterialTable& materials,
                    double fraction) {
  if (!(timestep > 0) || !std::isfinite(timestep)) {
    throw ConfigError("timestep must be > 0 (got " + std::to_string(timestep) + " s)");
  }
  if (limit.material < 0 || timestep <= limit.max_timestep) return;
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "timestep %.6g s exceeds the safe limit %.6g s (%.2f x the Rayleigh time %.6g s "
                "of the smallest particle, radius %.6g m, material \"%s\"); reduce the timestep "
                "to at most %.6g s",
                timestep, limit.max_timestep, fraction, limit.rayleigh_time, limit.radius,
                materials.name(limit.material).c_str(), limit.max_timestep);
  throw ConfigError(buffer);
}

}  // namespace gsx::dem

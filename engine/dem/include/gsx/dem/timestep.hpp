#pragma once
// The timestep guardrail: dt must not exceed a safe fraction of the Rayleigh time of the
// smallest, softest particle (the paper's 15 ns is 0.29 of it for 90 um glass).
#include "gsx/dem/material.hpp"
#include "gsx/dem/particles.hpp"

namespace gsx::dem {

inline constexpr double kDefaultRayleighFraction = 0.35;

// T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766), G = Y / (2 (1 + nu)).
double rayleigh_time(double radius, const Material& material);

struct TimestepLimit {
  double rayleigh_time = 0;  // smallest over the particles [s]
  double max_timestep = 0;   // fraction * rayleigh_time [s]
  double radius = 0;         // of the particle that sets it
  int material = -1;         // of the particle that sets it (-1: no particles)
};

TimestepLimit timestep_limit(const Particles& particles, const MaterialTable& materials,
                             double fraction = kDefaultRayleighFraction);
// Throws ConfigError naming the timestep, the limit and the fix when dt > limit.max_timestep.
void check_timestep(double timestep, const TimestepLimit& limit, const MaterialTable& materials,
                    double fraction = kDefaultRayleighFraction);

}  // namespace gsx::dem

#pragma once
// What World exposes about contacts: the tangential history (enumerable and restorable, for
// checkpoints) and the contact records of the latest force evaluation (for output and analysis).
// Partner j >= 0 is a particle (i < j); j = -1 - k is wall k.
#include <cstdint>

#include "gsx/dem/types.hpp"

namespace gsx::dem {

inline constexpr std::int32_t wall_partner(int wall) {
  return -1 - wall;
}
inline constexpr int wall_of_partner(std::int32_t partner) {
  return -1 - partner;
}

struct ContactHistoryEntry {
  std::int32_t i = 0;
  std::int32_t j = 0;
  Vec3 xi = Vec3::Zero();  // accumulated tangential displacement (eq. 4's integral)
};

struct ContactRecord {
  std::int32_t i = 0;
  std::int32_t j = 0;
  double overlap = 0;  // delta
  double fn = 0;       // signed normal force (positive = repulsive), with damping
  double ft = 0;       // |F_t|
  double kn = 0;
  double kt = 0;
  Vec3 normal = Vec3::Zero();  // unit, from j (or the wall) towards i
  Vec3 force = Vec3::Zero();   // total contact force on i
};

}  // namespace gsx::dem

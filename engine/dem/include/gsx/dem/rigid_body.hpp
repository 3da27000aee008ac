#pragma once
// Generic rigid bodies: a set of member particles that move together by translation (no body
// rotation; members do not spin). Each axis has its own motion mode:
//   kFixed       the body does not move along this axis;
//   kPrescribed  it moves at `velocity[a]`, which a controller may change every step;
//   kFree        it moves under (contact force + external force + mass * gravity) / mass, with
//                velocity Verlet like the grains; `external_force[a]` is the load a controller
//                sets.
// Plates, servo loading and drive springs are built on this (see layer/plate code).
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "gsx/dem/types.hpp"

namespace gsx::dem {

enum class AxisMotion : std::uint8_t { kFixed = 0, kPrescribed = 1, kFree = 2 };

struct RigidBodySpec {
  std::vector<std::int32_t> members;  // indices of particles already added, each free until now
  std::array<AxisMotion, 3> motion{AxisMotion::kFixed, AxisMotion::kFixed, AxisMotion::kFixed};
  Vec3 velocity = Vec3::Zero();  // initial or prescribed velocity
  double mass = 0;               // required (> 0) when an axis is free
  Vec3 external_force = Vec3::Zero();
};

struct RigidBody {
  std::array<AxisMotion, 3> motion{AxisMotion::kFixed, AxisMotion::kFixed, AxisMotion::kFixed};
  Vec3 position = Vec3::Zero();  // reference point (unwrapped): mean of the members at creation
  Vec3 velocity = Vec3::Zero();
  double mass = 0;
  Vec3 external_force = Vec3::Zero();
  // Results of the latest force evaluation, summed over the members in ascending id order:
  Vec3 contact_force = Vec3::Zero();            // from every contact (grains, other bodies, walls)
  Vec3 contact_force_from_free = Vec3::Zero();  // from contacts with free grains only
  std::vector<std::int32_t> members;            // ascending particle indices
  std::vector<Vec3> member_offsets;             // member position - body position (fixed)
};

class World;
// Called once per step after the contact forces are known and before the second half-kick: it
// may set the body's external_force (used by that half-kick and the next first half-kick) and
// its prescribed velocity (used from the next drift on). It must be deterministic; any state it
// keeps belongs in the caller's checkpoint.
using BodyController = std::function<void(const World& world, RigidBody& body)>;

}  // namespace gsx::dem

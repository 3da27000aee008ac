#pragma once
// What `gsx simulate` checks of an explicit scene's state, before the first step and while it
// runs, so that a scene the engine cannot integrate fails with the particle and the reason instead
// of writing rows of NaN or grains leaving at kilometres per second.
#include <cstdint>
#include <stdexcept>

#include "scene/scene.hpp"

namespace gsx::scene {

// A starting overlap beyond this fraction of the smaller radius is refused: Hertz's law (paper,
// eqs. 3-4) is for small overlaps, and the energy stored in a deep one throws the grains apart.
inline constexpr double kMaxStartOverlapFraction = 0.1;
// A grain faster than this fraction of its material's bar wave speed sqrt(E / rho) means the
// integration has broken down (a timestep too long for the overlaps, energy from nowhere).
inline constexpr double kMaxSpeedFraction = 0.1;

// Overlaps between particles, and between particles and walls, of the initialised world, beyond
// kMaxStartOverlapFraction, as problems at "/particles/<i>".
void check_start_overlaps(const dem::World& world, Diagnostics& diagnostics);

// The state went wrong during the run; what() names the particle, the step and the likely cause.
class SceneRunDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws SceneRunDiverged when a particle's position or velocity is not finite or its speed
// exceeds kMaxSpeedFraction of its material's wave speed.
void check_state_sound(const dem::World& world);

}  // namespace gsx::scene

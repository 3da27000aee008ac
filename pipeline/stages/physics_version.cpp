#include "stages/physics_version.hpp"

#include <fmt/format.h>

#include <gsx/dem/checkpoint_file.hpp>
#include <gsx/dem/physics_version.hpp>

namespace gsx::stages {

// The engine's physics version and its checkpoint format (a stage's checkpoints from another
// format cannot be continued). gsx's own version is left out: a release that changes no result
// must not recompute finished sweeps.
std::string physics_version() {
  return fmt::format("dem-physics-{}+checkpoint-{}", gsx::dem::kPhysicsVersion,
                     gsx::dem::kCheckpointFormatVersion);
}

}  // namespace gsx::stages

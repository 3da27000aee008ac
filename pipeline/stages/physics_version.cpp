#include "stages/physics_version.hpp"

#include <fmt/format.h>

#include <gsx/dem/checkpoint_file.hpp>

namespace gsx::stages {

// engine/dem has no physics version of its own yet; its checkpoint format version and gsx's
// version stand in for it (a release that changes results bumps GSX_VERSION).
std::string physics_version() {
  return fmt::format("gsx-{}+dem-checkpoint-{}", GSX_VERSION, gsx::dem::kCheckpointFormatVersion);
}

}  // namespace gsx::stages

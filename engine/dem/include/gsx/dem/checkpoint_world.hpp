#pragma once
// A World in checkpoint sections: materials and pair table, box and run parameters, walls,
// clock, every particle array, rigid bodies (motion modes, state, latest force sums) and the
// tangential contact history, so that a restored World steps bit-identically to the original.
// Controllers are code, not data: the caller re-installs them through the hook.
#include <functional>
#include <memory>

#include "gsx/dem/checkpoint_file.hpp"
#include "gsx/dem/world.hpp"

namespace gsx::dem {

void write_world_sections(const World& world, CheckpointFile& file);

struct WorldRestoreOptions {
  int threads = 0;  // the thread count never changes results
  // Called after the particles, walls and bodies are added and before resume(): installs
  // controllers and observers.
  std::function<void(World&)> before_resume;
};

std::unique_ptr<World> read_world_sections(const CheckpointFile& file,
                                           const WorldRestoreOptions& options);

}  // namespace gsx::dem

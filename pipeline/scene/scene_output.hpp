#pragma once
// The CSV files of `gsx simulate`: particles.csv (step,time,id,x,y,z,vx,vy,vz,wx,wy,wz) and
// contacts.csv (step,time,i,j,overlap,fn,ft; j = -1 - k for wall k; fn, ft magnitudes in N).
// Numbers are printed with 17 significant digits, so they read back as the same double. Both are
// written under temporary names and renamed into place by finish().
#include <cstdio>
#include <filesystem>

#include "gsx/dem/world.hpp"

namespace gsx::scene {

class SceneOutput {
 public:
  explicit SceneOutput(const std::filesystem::path& directory);
  ~SceneOutput();
  SceneOutput(const SceneOutput&) = delete;
  SceneOutput& operator=(const SceneOutput&) = delete;

  // Appends the current state (particles and every contact with positive overlap).
  void write(const dem::World& world);
  // Flushes, fsyncs and renames both files into place. Without it the temporaries are removed.
  void finish();

 private:
  std::filesystem::path directory_;
  std::FILE* particles_ = nullptr;
  std::FILE* contacts_ = nullptr;
  bool finished_ = false;
};

}  // namespace gsx::scene

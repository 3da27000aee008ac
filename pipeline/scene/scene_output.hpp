#pragma once
// The CSV files of `gsx simulate`: particles.csv (step,time,id,x,y,z,vx,vy,vz,wx,wy,wz) and
// contacts.csv (step,time,i,j,overlap,fn,ft; j = -1 - k for wall k; fn, ft magnitudes in N).
// Numbers are printed with 17 significant digits, so they read back as the same double. With VTK
// on, also vtk/{particles,contacts,box}_<k>.vtp of every output (vtk/snapshot_vtk.hpp; contacts
// with walls are not drawn) and particles.pvd, their time series. All are written under
// temporary names and renamed into place by finish().
#include <cstdio>
#include <filesystem>
#include <vector>

#include "gsx/dem/world.hpp"
#include "vtk/vtk_polydata.hpp"

namespace gsx::scene {

class SceneOutput {
 public:
  SceneOutput(const std::filesystem::path& directory, bool vtk);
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
  bool vtk_ = false;
  std::vector<vtk::CollectionEntry> vtk_entries_;
  std::size_t outputs_ = 0;
  bool finished_ = false;
};

}  // namespace gsx::scene

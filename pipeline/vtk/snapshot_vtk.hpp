#pragma once
// A layer snapshot (layer/snapshot_file.hpp) as three VTK PolyData files for ParaView:
//   particles: a point per grain (gouge and plate grains) with radius, velocity,
//              angular_velocity, body (-1 gouge, 0 bottom plate, 1 top plate), id (the line of the
//              snapshot file, from 0), and where analysed b, z and pe (NaN / -1 on plate grains);
//   contacts:  a line per contact from grain i to the nearest periodic image of grain j (so a
//              contact across the box is short, not a line through it), with overlap, fn, ft,
//              kn, kt, i, j;
//   box:       the outline of the cell (a layer's: x in [0, lx), z between its walls, over the y
//   extent
//              of its grains; a scene's: its box), with field data lo, hi and periodic.
// Every file carries the snapshot's time as field data TIME. Values are written as 32-bit floats
// (7 significant digits, for viewing); the snapshot files and the database keep full precision.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "layer/snapshot_file.hpp"

namespace gsx::vtk {

// Per particle of the snapshot (all particles, plate grains included), from the analyze stage.
struct ParticleMeasures {
  std::vector<double> b;   // NaN for plate grains
  std::vector<int> z;      // -1 for plate grains
  std::vector<double> pe;  // empty when the contacts carry no stiffness
};

struct SnapshotVtk {
  std::string particles;
  std::string contacts;
  std::string box;

  // The files by name in their .pvd part order (0 particles, 1 contacts, 2 box).
  std::array<std::pair<const char*, const std::string*>, 3> parts() const {
    return {{{"particles", &particles}, {"contacts", &contacts}, {"box", &box}}};
  }
};

// The box drawn, and the lengths contacts are wrapped by on its periodic axes.
struct Cell {
  std::array<double, 3> lo{};
  std::array<double, 3> hi{};
  std::array<bool, 3> periodic{};
};

// A sheared layer's cell: periodic over lx along x, between its walls over lz along z, and y over
// the extent of its grains (plates included).
Cell layer_cell(const layer::SnapshotData& snapshot, double lx, double lz);

// `time` is written as TIME.
SnapshotVtk snapshot_vtk(const layer::SnapshotData& snapshot, double time, const Cell& cell,
                         const ParticleMeasures* measures = nullptr);

}  // namespace gsx::vtk

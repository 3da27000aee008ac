#pragma once
// The snapshot format of a sheared layer, one for the shear stage and `gsx simulate` layer
// scenes, read by the analyze stage and by `gsx network --snapshot`. Text, tab-separated:
//   gsx-snapshot 2 <step> <time> <shear_displacement> <grain_count> <particles> <contacts>
//   one line per particle:  x y z radius body vx vy vz wx wy wz
//                           (body -1: gouge grain, 0/1: bottom/top plate; ids are line numbers
//                           from 0, gouge grains first)
//   one line per contact:   i j overlap fn ft kn kt
//                           (grain-grain and grain-plate; the z walls are left out)
// SI units; numbers in shortest round-trip form, so a snapshot reads back bit for bit. Version 1
// (no velocities, no overlap) is still read.
#include <array>
#include <cstdint>
#include <filesystem>
#include <gsx/dem/layer_sample.hpp>
#include <gsx/network/snapshot.hpp>
#include <string>
#include <vector>

namespace gsx::layer {

struct SnapshotData {
  std::uint64_t step = 0;
  double time = 0.0;  // s, of the engine (since packing)
  double shear_displacement = 0.0;
  std::size_t grain_count = 0;
  std::vector<std::array<double, 3>> position;
  std::vector<double> radius;
  std::vector<int> body;                                // -1 gouge, 0 bottom plate, 1 top plate
  std::vector<std::array<double, 3>> velocity;          // zero in a version 1 file
  std::vector<std::array<double, 3>> angular_velocity;  // zero in a version 1 file
  std::vector<double> overlap;  // per contact, as network.contacts; zero in a version 1 file
  network::Snapshot network;    // plate grains flagged, contacts with their forces
};

std::string format_snapshot(const dem::LayerSnapshot& snapshot);
// Throws std::runtime_error naming the file and what is wrong with it.
SnapshotData read_snapshot(const std::filesystem::path& path);

// The name of the k-th snapshot of a run: snapshot_000007.tsv.
std::string snapshot_name(std::size_t index);

}  // namespace gsx::layer

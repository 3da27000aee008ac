#pragma once
// A shear stage's snapshot on disk, read by the analyze stage. Text, tab-separated:
//   gsx-snapshot 1 <step> <time> <shear_displacement> <grain_count> <particles> <contacts>
//   one line per particle:  x y z radius body          (body -1: gouge, 0/1: bottom/top plate)
//   one line per contact:   i j fn ft kn kt            (grain-grain and grain-plate; z walls left
//   out)
// Numbers in shortest round-trip form, so a snapshot reads back bit for bit.
#include <array>
#include <cstdint>
#include <filesystem>
#include <gsx/dem/layer_sample.hpp>
#include <gsx/network/snapshot.hpp>
#include <string>
#include <vector>

namespace gsx::stages {

struct SnapshotData {
  std::uint64_t step = 0;
  double time = 0.0;
  double shear_displacement = 0.0;
  std::size_t grain_count = 0;
  std::vector<std::array<double, 3>> position;
  std::vector<double> radius;
  network::Snapshot network;  // plate grains flagged, contacts with their forces
};

std::string format_snapshot(const dem::LayerSnapshot& snapshot);
SnapshotData read_snapshot(const std::filesystem::path& path);

}  // namespace gsx::stages

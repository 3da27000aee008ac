#pragma once
// Reading one snapshot for `gsx network` from CSV files (see docs/network.md):
//   CONTACTS.csv  header with at least i,j (particle ids); fn,ft,kn,kt all four or none (used
//                 for PE); other columns ignored. Each unordered pair once.
//   PARTICLES.csv header with at least id; optional plate (0 or 1: plate grains are not nodes).
// or, instead of PARTICLES.csv, a node count N (ids 0..N-1). Every problem is an InputError
// naming the file, the line and the reason.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gsx/network/snapshot.hpp"

namespace gsx::network_io {

struct SnapshotFiles {
  network::Snapshot snapshot;      // particle k is the k-th smallest id
  std::vector<std::uint32_t> ids;  // the file's id of each particle
};

SnapshotFiles read_snapshot_files(const std::string& contacts_path,
                                  const std::optional<std::string>& particles_path,
                                  std::optional<std::size_t> node_count);

}  // namespace gsx::network_io

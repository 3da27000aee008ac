#pragma once
// What `gsx network` writes into its output directory:
//   particles.csv  id,b,z[,pe] for each gouge particle (b: networkx normalized=True)
//   summary.json   the per-snapshot measures as top-level keys
// Each file goes to a temporary name, is flushed to disk and renamed, so a reader never sees a
// torn file.
#include <filesystem>
#include <string>

#include "gsx/network/contact_graph.hpp"
#include "gsx/network/measures.hpp"
#include "network_io/snapshot_files.hpp"

namespace gsx::network_io {

std::string particles_csv(const SnapshotFiles& files, const network::ContactGraph& graph,
                          const network::SnapshotAnalysis& analysis);
std::string summary_json(const network::SnapshotAnalysis& analysis);

void write_network_outputs(const std::filesystem::path& dir, const SnapshotFiles& files,
                           const network::ContactGraph& graph,
                           const network::SnapshotAnalysis& analysis);

}  // namespace gsx::network_io

#pragma once
// A stage's manifest (<stage dir>/manifest.json), the contract between a worker and the store:
// the artifacts it wrote with their SHA-256, which of them hold rows for which results table,
// and the worker's account of the attempt. Its existence marks the stage done.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gsx::stages {

struct Artifact {
  std::string path;  // relative to the stage directory
  std::string sha256;
  std::uint64_t bytes = 0;
  // Deleted once every stage reading it was done (execution.prune_snapshots,
  // exec/snapshot_pruning.hpp); its hash and size are kept for the provenance.
  bool pruned = false;
};

// The worker's account of the attempt that produced the artifacts, for the provenance table.
struct WorkerReport {
  std::string host;
  int threads = 1;
  std::string command_line;
  std::string started_at;
  std::string finished_at;
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;  // user + system
  std::int64_t peak_memory_bytes = 0;
};

struct Manifest {
  std::string stage_key;
  std::string kind;
  std::vector<Artifact> artifacts;
  // Results table -> artifact holding its rows (tab-separated, header of column names).
  std::map<std::string, std::string> tables;
  WorkerReport worker;
};

inline constexpr const char* kManifestFile = "manifest.json";

void write_manifest(const std::filesystem::path& stage_dir, const Manifest& manifest);
// std::nullopt when there is no manifest; throws std::runtime_error on a malformed one.
std::optional<Manifest> read_manifest(const std::filesystem::path& stage_dir);
// The same from a manifest kept under another name (exec/snapshot_pruning.hpp).
std::optional<Manifest> read_manifest_file(const std::filesystem::path& path);

}  // namespace gsx::stages

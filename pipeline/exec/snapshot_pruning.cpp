#include "exec/snapshot_pruning.hpp"

#include <algorithm>

namespace gsx::exec {

namespace {
bool is_snapshot(const stages::Artifact& artifact) {
  return artifact.path.rfind("snapshots/", 0) == 0;
}
}  // namespace

bool has_pruned_artifacts(const stages::Manifest& manifest) {
  return std::any_of(manifest.artifacts.begin(), manifest.artifacts.end(),
                     [](const stages::Artifact& a) { return a.pruned; });
}

std::uint64_t prune_snapshots(const std::filesystem::path& stage_dir) {
  auto manifest = stages::read_manifest(stage_dir);
  if (!manifest) return 0;
  bool marked = false;
  for (auto& artifact : manifest->artifacts) {
    if (is_snapshot(artifact) && !artifact.pruned) marked = artifact.pruned = true;
  }
  if (marked) stages::write_manifest(stage_dir, *manifest);
  std::uint64_t freed = 0;
  for (const auto& artifact : manifest->artifacts) {
    if (!artifact.pruned) continue;
    std::error_code error;
    const auto path = stage_dir / artifact.path;
    const auto bytes = std::filesystem::file_size(path, error);
    if (!error && std::filesystem::remove(path, error)) freed += bytes;
  }
  return freed;
}

}  // namespace gsx::exec

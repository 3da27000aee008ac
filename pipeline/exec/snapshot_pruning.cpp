#include "exec/snapshot_pruning.hpp"

#include <algorithm>

namespace gsx::exec {

namespace {
bool is_snapshot(const stages::Artifact& artifact) {
  return artifact.path.rfind("snapshots/", 0) == 0;
}
}  // namespace

std::optional<std::string> differs_from_pruned_original(const std::filesystem::path& stage_dir,
                                                        const stages::Manifest& recomputed) {
  const auto original_path = stage_dir / kPrunedManifestFile;
  if (!std::filesystem::exists(original_path)) return std::nullopt;
  const auto original = stages::read_manifest_file(original_path);
  for (const auto& before : original->artifacts) {
    const auto now = std::find_if(recomputed.artifacts.begin(), recomputed.artifacts.end(),
                                  [&](const stages::Artifact& a) { return a.path == before.path; });
    if (now == recomputed.artifacts.end() || now->sha256 != before.sha256) return before.path;
  }
  std::filesystem::remove(original_path);
  return std::nullopt;
}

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

#pragma once
// Pruning a shear segment's snapshots (execution.prune_snapshots; docs/pipeline.md, "Workdir
// size"). A segment's snapshot files (layer/snapshot_file.hpp, ~1.8 MB per 3000-grain snapshot)
// are read by its analyze stages only; once those are done the files are deleted and marked
// pruned in the segment's manifest, their SHA-256 and size kept. A segment whose snapshots were
// pruned is recomputed, bit-identically, when an analyze stage that needs them is pending (an
// analysis of another version, another experiment's analysis of a shared segment); the
// recomputed segment is checked against the hashes it had, on which its later segments were
// built. Segments are pruned only when every analysis any experiment of the workdir recorded
// for them is done.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "stages/manifest.hpp"

namespace gsx::exec {

// A recomputed segment's manifest before it was recomputed (exec/orchestrator.cpp).
inline constexpr const char* kPrunedManifestFile = "manifest.pruned.json";

// With kPrunedManifestFile in `stage_dir`: the first artifact whose SHA-256 in `recomputed`
// differs from the one it had (or is missing), if any; the file is removed when none does.
std::optional<std::string> differs_from_pruned_original(const std::filesystem::path& stage_dir,
                                                        const stages::Manifest& recomputed);

// True when the manifest has pruned artifacts.
bool has_pruned_artifacts(const stages::Manifest& manifest);

// Marks the snapshot files of the shear stage in `stage_dir` pruned in its manifest, then
// deletes them (in that order: a kill in between leaves files that the next prune deletes, never
// a manifest that names missing files as present). Returns the bytes freed.
std::uint64_t prune_snapshots(const std::filesystem::path& stage_dir);

}  // namespace gsx::exec

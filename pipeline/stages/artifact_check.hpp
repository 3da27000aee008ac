#pragma once
// Whether a done stage's artifacts still hold the bytes their manifest's SHA-256 names, the check
// every `gsx run` makes before trusting a stage (DESIGN.md, Stages, keys and resume).
//
// Hashing a sweep's workdir of tens of GB takes minutes, so a file is read only when it may have
// changed since it was last hashed: <stage>/artifact_stamps.json keeps, per artifact, the hash
// and the file's stamp (size, mtime, ctime, inode) when that hash was taken, by the worker that
// wrote it or by the last check that read it. A file with the same stamp and hash is trusted
// unread, as git trusts its index; any write, copy or restore changes the ctime or the inode, so
// it is read again. `gsx run --verify` reads every byte (ArtifactCheck::every_byte).
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "stages/manifest.hpp"

namespace gsx::stages {

enum class ArtifactCheck { unchanged_files_trusted, every_byte };

struct FileStamp {
  std::uint64_t bytes = 0;
  std::uint64_t inode = 0;
  std::int64_t mtime_ns = 0;
  std::int64_t ctime_ns = 0;
  std::string sha256;  // the hash the file had when stamped
  bool operator==(const FileStamp&) const = default;
};

struct ArtifactCheckResult {
  std::vector<std::string> damaged;  // missing or not matching their hash; empty when all intact
  // The stamps of the artifacts hashed by this check and found intact, to record
  // (record_artifact_stamps) so that the next check trusts them unread.
  std::map<std::string, FileStamp> newly_hashed;
};

inline constexpr const char* kArtifactStampsFile = "artifact_stamps.json";

// Pruned artifacts are not looked for. Reads <stage>/artifact_stamps.json, writes nothing.
ArtifactCheckResult check_artifacts(const std::filesystem::path& stage_dir,
                                    const Manifest& manifest, ArtifactCheck check);
// Adds the stamps to <stage>/artifact_stamps.json (written atomically).
void record_artifact_stamps(const std::filesystem::path& stage_dir,
                            const std::map<std::string, FileStamp>& stamps);
// The stamps of a manifest's artifacts as they are now, for the worker that has just written and
// hashed them.
std::map<std::string, FileStamp> stamps_of_written(const std::filesystem::path& stage_dir,
                                                   const Manifest& manifest);

}  // namespace gsx::stages

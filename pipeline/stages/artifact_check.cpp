#include "stages/artifact_check.hpp"

#include <sys/stat.h>

#include <nlohmann/json.hpp>
#include <optional>

#include "util/atomic_file.hpp"
#include "util/sha256.hpp"

namespace gsx::stages {
namespace {

using nlohmann::json;

std::int64_t nanoseconds(const timespec& t) {
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

// The file's stamp without its hash; std::nullopt when it is not a regular file.
std::optional<FileStamp> stat_stamp(const std::filesystem::path& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0 || !S_ISREG(status.st_mode)) return std::nullopt;
  return FileStamp{static_cast<std::uint64_t>(status.st_size),
                   static_cast<std::uint64_t>(status.st_ino), nanoseconds(status.st_mtim),
                   nanoseconds(status.st_ctim), ""};
}

std::map<std::string, FileStamp> read_stamps(const std::filesystem::path& stage_dir) {
  std::map<std::string, FileStamp> stamps;
  const auto path = stage_dir / kArtifactStampsFile;
  if (!std::filesystem::exists(path)) return stamps;
  try {
    const json document = json::parse(util::read_text_file(path));
    for (const auto& [name, s] : document.items()) {
      stamps[name] = {s.at("bytes").get<std::uint64_t>(), s.at("inode").get<std::uint64_t>(),
                      s.at("mtime_ns").get<std::int64_t>(), s.at("ctime_ns").get<std::int64_t>(),
                      s.at("sha256").get<std::string>()};
    }
  } catch (const json::exception&) {
    stamps.clear();  // an unreadable record only costs a full check
  }
  return stamps;
}

}  // namespace

ArtifactCheckResult check_artifacts(const std::filesystem::path& stage_dir,
                                    const Manifest& manifest, ArtifactCheck check) {
  const auto recorded = check == ArtifactCheck::every_byte ? std::map<std::string, FileStamp>{}
                                                           : read_stamps(stage_dir);
  ArtifactCheckResult result;
  for (const auto& artifact : manifest.artifacts) {
    if (artifact.pruned) continue;
    const auto path = stage_dir / artifact.path;
    auto stamp = stat_stamp(path);
    if (!stamp || stamp->bytes != artifact.bytes) {
      result.damaged.push_back(artifact.path);
      continue;
    }
    stamp->sha256 = artifact.sha256;
    const auto it = recorded.find(artifact.path);
    if (it != recorded.end() && it->second == *stamp) continue;
    // Stamped before reading: a write during the read leaves a stamp that will not match.
    if (util::sha256_file(path) != artifact.sha256) {
      result.damaged.push_back(artifact.path);
    } else {
      result.newly_hashed.emplace(artifact.path, *stamp);
    }
  }
  return result;
}

void record_artifact_stamps(const std::filesystem::path& stage_dir,
                            const std::map<std::string, FileStamp>& stamps) {
  if (stamps.empty()) return;
  auto all = read_stamps(stage_dir);
  for (const auto& [name, stamp] : stamps) all[name] = stamp;
  json document = json::object();
  for (const auto& [name, s] : all) {
    document[name] = {{"sha256", s.sha256},
                      {"bytes", s.bytes},
                      {"inode", s.inode},
                      {"mtime_ns", s.mtime_ns},
                      {"ctime_ns", s.ctime_ns}};
  }
  util::write_file_atomically(stage_dir / kArtifactStampsFile, document.dump(1) + "\n");
}

std::map<std::string, FileStamp> stamps_of_written(const std::filesystem::path& stage_dir,
                                                   const Manifest& manifest) {
  std::map<std::string, FileStamp> stamps;
  for (const auto& artifact : manifest.artifacts) {
    auto stamp = stat_stamp(stage_dir / artifact.path);
    if (!stamp || stamp->bytes != artifact.bytes) continue;
    stamp->sha256 = artifact.sha256;
    stamps.emplace(artifact.path, *stamp);
  }
  return stamps;
}

}  // namespace gsx::stages

#pragma once
// The checkpoint container: named binary sections in one versioned, checksummed file.
//
// Layout (little-endian):
//   8 bytes   magic "GSXCKPT1"
//   u32       format version (kCheckpointFormatVersion)
//   u32       number of sections
//   u64       payload size in bytes
//   payload   per section: u64 name length, name, u64 data length, data
//   u64       FNV-1a 64 checksum of everything before it
// Files are written to a temporary name in the same directory, fsynced and renamed, so a reader
// sees either the old file or the complete new one. A wrong magic or version, a truncated file
// or a checksum mismatch is refused with a CheckpointError naming the file and the reason.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "gsx/dem/checkpoint_bytes.hpp"

namespace gsx::dem {

// Bump whenever the layout of the container or of any section changes; older files are refused.
inline constexpr std::uint32_t kCheckpointFormatVersion = 1;

class CheckpointFile {
 public:
  // Sections keep the order they were added in; names are unique.
  void add(std::string name, Bytes data);
  bool has(const std::string& name) const;
  // Throws CheckpointError if the section is missing.
  const Bytes& section(const std::string& name) const;
  const std::vector<std::pair<std::string, Bytes>>& sections() const { return sections_; }

  // The whole file as bytes, checksum included.
  Bytes encode() const;
  // Parses bytes produced by encode(); `source` names them in error messages.
  static CheckpointFile decode(const Bytes& bytes, const std::string& source);

  // Atomic write: temporary file, fsync, rename, fsync of the directory.
  void write(const std::filesystem::path& path) const;
  static CheckpointFile read(const std::filesystem::path& path);

 private:
  std::vector<std::pair<std::string, Bytes>> sections_;
};

// FNV-1a, 64-bit.
std::uint64_t fnv1a64(const std::byte* data, std::size_t size);

}  // namespace gsx::dem

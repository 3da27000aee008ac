#pragma once
// Crash-safe file writes: the content goes to a temporary name in the same directory, is fsynced,
// renamed over the final name, and the directory is fsynced, so a reader sees the old file or the
// complete new one, never a torn one (DESIGN.md, Stages, keys and resume).
#include <filesystem>
#include <string_view>

namespace gsx::util {

void write_file_atomically(const std::filesystem::path& path, std::string_view content);
// Renames an already written and closed file into place after fsyncing it and its directory.
void publish_file(const std::filesystem::path& temporary, const std::filesystem::path& final_path);
void fsync_directory(const std::filesystem::path& directory);
std::string read_text_file(const std::filesystem::path& path);

}  // namespace gsx::util

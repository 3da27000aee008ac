#pragma once
// A failure of the machine rather than of the input: a full disk, a read-only filesystem, a
// missing permission, a path that is a file where a directory is needed. gsx reports it with the
// path and the system's reason, under its own exit code (cli/commands.hpp, kEnvironment).
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace gsx::util {

class EnvironmentError : public std::runtime_error {
 public:
  // `action` says what was attempted ("cannot write"); `error` is the errno it failed with.
  EnvironmentError(const std::string& action, const std::filesystem::path& path, int error)
      : std::runtime_error(action + " " + path.string() + ": " + std::strerror(error)) {}
  // A message that already names the path and the cause (SQLite's, for one).
  explicit EnvironmentError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace gsx::util

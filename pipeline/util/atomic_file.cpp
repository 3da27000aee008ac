#include "util/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "util/environment_error.hpp"

namespace gsx::util {
namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path) {
  throw EnvironmentError(what, path, errno);
}

// As fail(), after removing the temporary file a failed write leaves (a full disk would
// otherwise leave a .tmp.* file behind).
[[noreturn]] void fail_and_remove(const std::string& what, const std::filesystem::path& temporary,
                                  int fd) {
  const int error = errno;
  ::close(fd);
  ::unlink(temporary.c_str());
  throw EnvironmentError(what, temporary, error);
}

void fsync_path(const std::filesystem::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) fail("cannot open", path);
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) fail("cannot fsync", path);
}

}  // namespace

void fsync_directory(const std::filesystem::path& directory) {
  fsync_path(directory.empty() ? std::filesystem::path(".") : directory, O_RDONLY | O_DIRECTORY);
}

void publish_file(const std::filesystem::path& temporary, const std::filesystem::path& final_path) {
  fsync_path(temporary, O_RDONLY);
  if (::rename(temporary.c_str(), final_path.c_str()) != 0) fail("cannot rename onto", final_path);
  fsync_directory(final_path.parent_path());
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path temporary =
      path.parent_path() / (".tmp." + path.filename().string() + "." + std::to_string(::getpid()));
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot create", temporary);
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail_and_remove("cannot write", temporary, fd);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail_and_remove("cannot fsync", temporary, fd);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw EnvironmentError("cannot write", temporary, error);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw EnvironmentError("cannot rename onto", path, error);
  }
  fsync_directory(path.parent_path());
}

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

}  // namespace gsx::util

#include "exec/owner_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>

#include "exec/workdir.hpp"

namespace gsx::exec {
namespace {

struct Owner {
  long pid = 0;
  std::string host;
};

std::optional<Owner> parse_owner(const std::string& text) {
  std::istringstream in(text);
  Owner owner;
  if (!(in >> owner.pid >> owner.host)) return std::nullopt;
  return owner;
}

std::string read_fd(int fd) {
  std::string text;
  char buffer[256];
  ::lseek(fd, 0, SEEK_SET);
  ssize_t n = 0;
  while ((n = ::read(fd, buffer, sizeof buffer)) > 0)
    text.append(buffer, static_cast<std::size_t>(n));
  return text;
}

}  // namespace

OwnerLock::OwnerLock(std::filesystem::path path) : path_(std::move(path)) {
  for (int attempt = 0; attempt < 10; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw std::runtime_error("cannot open " + path_.string() + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const auto owner = parse_owner(read_fd(fd_));
      ::close(fd_);
      fd_ = -1;
      throw LockHeld(path_, owner ? std::to_string(owner->pid) : "?", owner ? owner->host : "?");
    }
    // The previous holder may have unlinked the file between our open and flock: retry then.
    struct stat held {
    }, named{};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
      if (const auto owner = parse_owner(read_fd(fd_))) {
        taken_over_from_ = fmt::format("pid {} on {}", owner->pid, owner->host);
      }
      const std::string me = fmt::format("{} {}\n", ::getpid(), host_name());
      if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) < 0) {
        const int error = errno;
        ::close(fd_);
        throw std::runtime_error("cannot write " + path_.string() + ": " + std::strerror(error));
      }
      ::fsync(fd_);
      return;
    }
    ::close(fd_);
    fd_ = -1;
  }
  throw std::runtime_error("could not take the lock " + path_.string());
}

OwnerLock::~OwnerLock() {
  if (fd_ < 0) return;
  // Unlinked while still held: whoever opens the name next makes a new file, and one that opened
  // the old file before the unlink sees, after its flock, that the name is no longer it.
  ::unlink(path_.c_str());
  ::close(fd_);
}

bool lock_is_held(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0;
  ::close(fd);
  return held;
}

}  // namespace gsx::exec

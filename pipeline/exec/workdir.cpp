#include "exec/workdir.hpp"

#include <fcntl.h>
#include <fmt/chrono.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <sstream>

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

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch());
  return fmt::format("{:%Y-%m-%dT%H:%M:%S}.{:03d}Z",
                     fmt::gmtime(std::chrono::system_clock::to_time_t(now)),
                     static_cast<int>(ms.count() % 1000));
}

WorkdirLock::WorkdirLock(const Workdir& workdir) : path_(workdir.lock_file()) {
  // The kernel's flock is released when its holder dies, so a lock file whose flock can be taken
  // belongs to a dead process; the PID inside is for people.
  for (int attempt = 0; attempt < 10; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw WorkdirLocked("cannot open " + path_.string() + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const auto owner = parse_owner(read_fd(fd_));
      ::close(fd_);
      fd_ = -1;
      throw WorkdirLocked(fmt::format(
          "workdir {} is in use by gsx process {} on {}; wait for it to finish or stop it",
          workdir.root.string(), owner ? std::to_string(owner->pid) : "?",
          owner ? owner->host : "?"));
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
        throw WorkdirLocked("cannot write " + path_.string() + ": " + std::strerror(errno));
      }
      ::fsync(fd_);
      return;
    }
    ::close(fd_);
    fd_ = -1;
  }
  throw WorkdirLocked("could not take the lock " + path_.string());
}

WorkdirLock::~WorkdirLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace gsx::exec

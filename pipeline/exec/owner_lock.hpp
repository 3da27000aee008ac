#pragma once
// Exclusive ownership of something on disk for the lifetime of the object: an flock on a lock file
// that names its holder ("<pid> <host>"). The kernel releases an flock when its holder dies, so a
// lock file whose flock can be taken was left by a dead process and is taken over; the file is
// removed when the lock is released, so a workdir keeps none after a clean exit.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace gsx::exec {

// A live process holds the lock; its PID and host as the lock file gives them ("?" if unreadable).
class LockHeld : public std::runtime_error {
 public:
  LockHeld(const std::filesystem::path& path, std::string pid, std::string host)
      : std::runtime_error(path.string() + " is held by gsx process " + pid + " on " + host),
        pid_(std::move(pid)),
        host_(std::move(host)) {}
  const std::string& pid() const { return pid_; }
  const std::string& host() const { return host_; }

 private:
  std::string pid_;
  std::string host_;
};

class OwnerLock {
 public:
  // Throws LockHeld when a live process holds it, std::runtime_error when it cannot be opened.
  explicit OwnerLock(std::filesystem::path path);
  OwnerLock(const OwnerLock&) = delete;
  OwnerLock& operator=(const OwnerLock&) = delete;
  ~OwnerLock();
  // Set when the lock was taken over from a dead process: "pid 123 on host".
  const std::optional<std::string>& taken_over_from() const { return taken_over_from_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::optional<std::string> taken_over_from_;
};

// Some process holds the flock on `path` now (false when there is no such file).
bool lock_is_held(const std::filesystem::path& path);

}  // namespace gsx::exec

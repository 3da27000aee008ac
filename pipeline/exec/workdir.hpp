#pragma once
// A workdir's layout and its lock:
//   <workdir>/gsx.sqlite          the results database (one writer: the orchestrator)
//   <workdir>/gsx.lock            held by the gsx run that owns the workdir (PID and host inside)
//   <workdir>/gsx.log             the orchestrator's log
//   <workdir>/stages/<key>/       one directory per stage: stage.json, stage.log, progress.json,
//                                 work/ (checkpoints), artifacts, manifest.json when done
//   <workdir>/figures/            the report's figures (copied from the report stage)
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "exec/owner_lock.hpp"

namespace gsx::exec {

struct Workdir {
  std::filesystem::path root;
  std::filesystem::path database() const { return root / "gsx.sqlite"; }
  std::filesystem::path lock_file() const { return root / "gsx.lock"; }
  std::filesystem::path log_file() const { return root / "gsx.log"; }
  std::filesystem::path stages() const { return root / "stages"; }
  std::filesystem::path stage(const std::string& key) const { return stages() / key; }
  std::filesystem::path figures() const { return root / "figures"; }
  std::filesystem::path vtk() const { return root / "vtk"; }  // a .pvd per run (ParaView)
};

class WorkdirLocked : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Exclusive ownership of a workdir for the lifetime of the object (an OwnerLock on gsx.lock). A
// lock file left by a process that died is taken over; a live owner makes the constructor throw
// WorkdirLocked naming its PID and host.
class WorkdirLock {
 public:
  explicit WorkdirLock(const Workdir& workdir);
  // Set when the lock was taken over from a dead process: "pid 123 on host".
  const std::optional<std::string>& taken_over_from() const { return lock_.taken_over_from(); }

 private:
  OwnerLock lock_;
};

// A gsx run holds the workdir's lock now (the database may change while it is read).
bool workdir_in_use(const Workdir& workdir);

std::string host_name();
// Current UTC time as ISO 8601 with milliseconds.
std::string utc_now();

}  // namespace gsx::exec

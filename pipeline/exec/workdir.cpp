#include "exec/workdir.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>

namespace gsx::exec {

bool workdir_in_use(const Workdir& workdir) {
  return lock_is_held(workdir.lock_file());
}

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

WorkdirLock::WorkdirLock(const Workdir& workdir) try : lock_(workdir.lock_file()) {
} catch (const LockHeld& held) {
  throw WorkdirLocked(
      fmt::format("workdir {} is in use by gsx process {} on {}; wait for it to finish or stop it",
                  workdir.root.string(), held.pid(), held.host()));
} catch (const std::runtime_error& error) {
  throw WorkdirLocked(error.what());
}

}  // namespace gsx::exec

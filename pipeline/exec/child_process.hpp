#pragma once
// Starting a worker as a child process and collecting it. Arguments go as argv, never through a
// shell. The child gets its own process group (the orchestrator forwards signals itself), dies
// with the orchestrator (PR_SET_PDEATHSIG), and writes stdout and stderr to a log file.
#include <sys/types.h>

#include <csignal>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gsx::exec {

struct ChildExit {
  pid_t pid = 0;
  int exit_code = 0;  // exit status, or 128 + signal number when killed by a signal
  std::optional<int> signal;
  double cpu_seconds = 0.0;  // user + system
  std::int64_t peak_memory_bytes = 0;
};

// SIGTERM and SIGINT, how the orchestrator asks a worker to stop. spawn_child starts the child
// with them blocked, so that a stop asked for while it starts up stays pending (their default
// action would kill the stage before it could checkpoint); the worker unblocks them once its
// handlers are installed. Async-signal-safe.
sigset_t stop_signals();

// Throws std::runtime_error if the process cannot be started.
pid_t spawn_child(const std::vector<std::string>& argv, const std::filesystem::path& log_file,
                  int threads);
// A child that has exited, if any (does not block).
std::optional<ChildExit> reap_child();
// The path of the running executable, for starting workers of the same build.
std::filesystem::path current_executable();

}  // namespace gsx::exec

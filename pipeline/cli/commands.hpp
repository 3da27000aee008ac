#pragma once
// Each subcommand of `gsx` lives in its own file and registers itself here.
#include <CLI/CLI.hpp>

namespace gsx::cli {

// Exit codes by kind of error, so scripts can tell them apart.
enum ExitCode : int {
  kOk = 0,
  kFailure = 1,    // a stage or run failed
  kUsage = 2,      // bad command line
  kBadInput = 3,   // invalid experiment, scene or data file
  kLocked = 4,     // workdir owned by another gsx process
  kInterrupted = 130,
};

}  // namespace gsx::cli

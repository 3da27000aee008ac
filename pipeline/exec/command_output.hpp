#pragma once
// Running a program to completion and capturing what it prints: the scheduler's commands
// (sbatch, squeue, scontrol, scancel). Arguments go as argv, never through a shell.
#include <string>
#include <vector>

namespace gsx::exec {

struct CommandOutput {
  int exit_code = 0;  // 127 when the program cannot be started
  std::string out;
  std::string err;
  bool ok() const { return exit_code == 0; }
};

// Searches PATH for argv[0]. Throws std::runtime_error only when no process can be made.
CommandOutput run_command(const std::vector<std::string>& argv);

}  // namespace gsx::exec

#pragma once
// Each subcommand of `gsx` lives in its own file (cli/<verb>_command.cpp) and exposes one
// registration function, declared here and called from main.cpp:
//   void add_<verb>_command(CLI::App& app, int& exit_code);
// The callback sets exit_code; errors the user can fix are reported by throwing gsx::cli::UserError
// (or a subclass), which main() prints and maps to its exit code.
#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

namespace gsx::cli {

// Exit codes by kind of error, so scripts can tell them apart.
enum ExitCode : int {
  kOk = 0,
  kFailure = 1,   // a stage or run failed
  kUsage = 2,     // bad command line
  kBadInput = 3,  // invalid experiment, scene or data file
  kLocked = 4,    // workdir owned by another gsx process
  kEnvironment =
      5,  // the machine refused: disk full, read-only, permission, a file for a directory
  kInterrupted = 130,
};

// An error in what the user gave (a file, a field, an option): printed as is, no stack of causes.
class UserError : public std::runtime_error {
 public:
  explicit UserError(const std::string& message, int exit_code = kBadInput)
      : std::runtime_error(message), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

// Registration functions, one per subcommand (cli/<verb>_command.cpp).
void add_run_command(CLI::App& app, int& exit_code);
void add_status_command(CLI::App& app, int& exit_code);
void add_cancel_command(CLI::App& app, int& exit_code);
void add_query_command(CLI::App& app, int& exit_code);
void add_validate_command(CLI::App& app, int& exit_code);
void add_dag_command(CLI::App& app, int& exit_code);
void add_report_command(CLI::App& app, int& exit_code);
void add_worker_command(CLI::App& app, int& exit_code);
void add_simulate_command(CLI::App& app, int& exit_code);
void add_network_command(CLI::App& app, int& exit_code);
void add_export_command(CLI::App& app, int& exit_code);
void add_import_command(CLI::App& app, int& exit_code);

}  // namespace gsx::cli

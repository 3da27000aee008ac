// The `gsx` command line: one executable, one subcommand per verb (see cli/commands.hpp).
#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/parse_and_run.hpp"

int main(int argc, char** argv) {
  CLI::App app{"gsx: computational experiments on sheared granular layers"};
  app.set_version_flag("--version", GSX_VERSION);
  app.require_subcommand(1);
  int exit_code = gsx::cli::kOk;
  // Subcommands register here, one line each.
  gsx::cli::add_run_command(app, exit_code);
  gsx::cli::add_status_command(app, exit_code);
  gsx::cli::add_cancel_command(app, exit_code);
  gsx::cli::add_query_command(app, exit_code);
  gsx::cli::add_validate_command(app, exit_code);
  gsx::cli::add_dag_command(app, exit_code);
  gsx::cli::add_report_command(app, exit_code);
  gsx::cli::add_worker_command(app, exit_code);
  gsx::cli::add_simulate_command(app, exit_code);
  gsx::cli::add_network_command(app, exit_code);
  gsx::cli::add_export_command(app, exit_code);
  gsx::cli::add_import_command(app, exit_code);
  return gsx::cli::parse_and_run(app, argc, argv, exit_code);
}

// gsx_synthetic: the gsx command line with the synthetic stage kinds (synthetic_stages.hpp) in
// place of the engine-backed ones, for the integration tests of the executor and the store.
#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/parse_and_run.hpp"
#include "synthetic_stages.hpp"

int main(int argc, char** argv) {
  gsx::testing::register_synthetic_stages(gsx::stages::stage_kinds());
  CLI::App app{"gsx with synthetic stages (tests only)"};
  app.require_subcommand(1);
  int exit_code = gsx::cli::kOk;
  gsx::cli::add_run_command(app, exit_code);
  gsx::cli::add_status_command(app, exit_code);
  gsx::cli::add_cancel_command(app, exit_code);
  gsx::cli::add_query_command(app, exit_code);
  gsx::cli::add_validate_command(app, exit_code);
  gsx::cli::add_dag_command(app, exit_code);
  gsx::cli::add_worker_command(app, exit_code);
  return gsx::cli::parse_and_run(app, argc, argv, exit_code);
}

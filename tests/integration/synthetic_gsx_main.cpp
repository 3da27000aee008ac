// gsx_synthetic: the gsx command line with the synthetic stage kinds (synthetic_stages.hpp) in
// place of the engine-backed ones, for the integration tests of the executor and the store.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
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
  gsx::cli::remember_command_line(argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const gsx::cli::UserError& e) {
    std::cerr << "gsx: error: " << e.what() << "\n";
    return e.exit_code();
  } catch (const std::exception& e) {
    std::cerr << "gsx: internal error: " << e.what() << "\n";
    return gsx::cli::kFailure;
  }
  return exit_code;
}

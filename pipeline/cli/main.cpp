// The `gsx` command line: one executable, one subcommand per verb (see cli/commands.hpp).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"gsx: computational experiments on sheared granular layers"};
  app.set_version_flag("--version", GSX_VERSION);
  app.require_subcommand(1);
  int exit_code = gsx::cli::kOk;
  // Subcommands register here, one line each.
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

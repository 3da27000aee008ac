// The `gsx` command line: one executable, one subcommand per verb.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"gsx: computational experiments on sheared granular layers"};
  app.set_version_flag("--version", GSX_VERSION);
  app.require_subcommand(1);
  int exit_code = gsx::cli::kOk;
  (void)exit_code;
  CLI11_PARSE(app, argc, argv);
  return exit_code;
}

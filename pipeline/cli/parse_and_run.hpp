#pragma once
// What every gsx executable does with its registered subcommands: the options every subcommand
// shares (-v/--verbose, -q/--quiet), parsing and running, and mapping what it throws to the exit
// codes of cli/commands.hpp with a one-line message.
#include <CLI/CLI.hpp>

namespace gsx::cli {

// `exit_code` is the one the subcommands' callbacks set; returned when nothing was thrown.
int parse_and_run(CLI::App& app, int argc, char** argv, const int& exit_code);

}  // namespace gsx::cli

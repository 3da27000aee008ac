#include "cli/parse_and_run.hpp"

#include <exception>
#include <filesystem>
#include <iostream>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "util/environment_error.hpp"
#include "util/long_lines.hpp"

namespace gsx::cli {

int parse_and_run(CLI::App& app, int argc, char** argv, const int& exit_code) {
  // The main app's option callbacks run before any subcommand's, so the level is known when a
  // subcommand sets up its logging; fallthrough accepts them after the subcommand too.
  auto* verbose = app.add_flag_callback(
      "-v,--verbose", [] { set_log_verbosity(LogVerbosity::verbose); },
      "Log debug messages too (also SPDLOG_LEVEL=debug)");
  app.add_flag_callback(
         "-q,--quiet", [] { set_log_verbosity(LogVerbosity::quiet); },
         "Log warnings and errors only (also SPDLOG_LEVEL=warn)")
      ->excludes(verbose);
  // Subcommands copy their parent's settings when they are added, which was before this.
  for (CLI::App* command : app.get_subcommands({})) command->fallthrough();
  remember_command_line(argc, argv);
  try {
    set_log_verbosity(LogVerbosity::from_environment);
    set_up_logging();  // to stderr: stdout is for results (query rows, summaries)
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every other parse error (an unknown option, a missing file
    // given as an argument, a value out of range) is a bad command line, whatever CLI11's code.
    return app.exit(e) == 0 ? kOk : kUsage;
  } catch (const UserError& e) {
    std::cerr << "gsx: error: " << util::with_long_lines_cut(e.what()) << "\n";
    return e.exit_code();
  } catch (const util::EnvironmentError& e) {
    std::cerr << "gsx: error: " << util::with_long_lines_cut(e.what()) << "\n";
    return kEnvironment;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "gsx: error: " << util::with_long_lines_cut(e.what()) << "\n";
    return kEnvironment;
  } catch (const std::exception& e) {
    std::cerr << "gsx: internal error: " << util::with_long_lines_cut(e.what()) << "\n";
    return kFailure;
  }
  return exit_code;
}

}  // namespace gsx::cli

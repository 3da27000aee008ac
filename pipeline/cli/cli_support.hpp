#pragma once
// Helpers the subcommands share: reading an experiment with its diagnostics mapped to a UserError,
// the default workdir, logging.
#include <filesystem>
#include <string>

#include "experiment/experiment.hpp"

namespace gsx::cli {

// The experiment at `path`, or the embedded quickstart when `path` is empty. Invalid input throws
// UserError (exit code kBadInput) listing every problem.
experiment::Experiment load_experiment_or_fail(const std::string& path);
// runs/<experiment name> unless the user chose one.
std::filesystem::path default_workdir(const experiment::Experiment& experiment);
// Console logging (stderr), and a log file as well when `log_file` is given, at the level that
// -v/-q chose, else SPDLOG_LEVEL's (trace, debug, info, warn, error, critical, off), else info.
void set_up_logging(const std::filesystem::path& log_file = {});
enum class LogVerbosity { from_environment, verbose, quiet };
void set_log_verbosity(LogVerbosity verbosity);
// Whole command line, for provenance.
std::string joined_command_line();
void remember_command_line(int argc, char** argv);

}  // namespace gsx::cli

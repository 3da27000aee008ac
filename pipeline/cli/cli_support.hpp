#pragma once
// Helpers the subcommands share: reading an experiment with its diagnostics mapped to a UserError,
// the default workdir, logging.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <string>

#include "exec/workdir.hpp"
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
// A quantity given on the command line ("500 kPa", or a number in `unit`), read as the JSON's
// quantities are (experiment/units.hpp): it must be finite and > 0, else UserError (kUsage)
// naming the option.
double quantity_option(const std::string& text, const char* option, const char* unit);
// A number option that must be finite and at least `minimum`; CLI11's own number checks let NaN
// and infinities through (every comparison with NaN is false).
CLI::Validator finite_at_least(double minimum);
// Where the experiments named `name` in the workdir's store came from ("import" or "file",
// store::ResultsStore::experiment_origin); std::nullopt when none, or when there is no database
// or it cannot be read (gsx run sets a damaged one aside and rebuilds it).
std::optional<std::string> recorded_origin(const exec::Workdir& workdir, const std::string& name);
// Whole command line, for provenance.
std::string joined_command_line();
void remember_command_line(int argc, char** argv);

}  // namespace gsx::cli

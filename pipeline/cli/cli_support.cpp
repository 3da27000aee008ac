#include "cli/cli_support.hpp"

#include <fmt/format.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdlib>
#include <string_view>

#include "cli/commands.hpp"
#include "experiment/units.hpp"
#include "store/results_store.hpp"
#include "util/environment_error.hpp"

namespace gsx::cli {
namespace {

std::string& command_line_storage() {
  static std::string text;
  return text;
}

LogVerbosity& verbosity_storage() {
  static LogVerbosity verbosity = LogVerbosity::from_environment;
  return verbosity;
}

spdlog::level::level_enum chosen_level() {
  switch (verbosity_storage()) {
    case LogVerbosity::verbose:
      return spdlog::level::debug;
    case LogVerbosity::quiet:
      return spdlog::level::warn;
    case LogVerbosity::from_environment:
      break;
  }
  const char* named = std::getenv("SPDLOG_LEVEL");
  if (named == nullptr || *named == '\0') return spdlog::level::info;
  const auto level = spdlog::level::from_str(named);  // "off" for a name it does not know
  if (level == spdlog::level::off && std::string_view(named) != "off") {
    throw UserError(fmt::format("SPDLOG_LEVEL=\"{}\" is not a level: trace, debug, info, warn, "
                                "error, critical or off",
                                named),
                    kUsage);
  }
  return level;
}

}  // namespace

experiment::Experiment load_experiment_or_fail(const std::string& path) {
  try {
    return path.empty() ? experiment::load_quickstart_experiment()
                        : experiment::load_experiment_file(path);
  } catch (const experiment::InvalidExperiment& e) {
    throw UserError(e.what(), kBadInput);
  }
}

std::filesystem::path default_workdir(const experiment::Experiment& experiment) {
  return std::filesystem::path("runs") / experiment.name;
}

void set_up_logging(const std::filesystem::path& log_file) {
  std::vector<spdlog::sink_ptr> sinks{std::make_shared<spdlog::sinks::stderr_color_sink_mt>()};
  if (!log_file.empty()) {
    try {
      sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(log_file.string()));
    } catch (const spdlog::spdlog_ex& e) {  // its message names the file and the reason
      throw util::EnvironmentError(std::string("cannot open the log file: ") + e.what());
    }
  }
  auto logger = std::make_shared<spdlog::logger>("gsx", sinks.begin(), sinks.end());
  logger->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%^%l%$] %v");
  logger->flush_on(spdlog::level::info);
  logger->set_level(chosen_level());
  spdlog::set_default_logger(logger);
}

void set_log_verbosity(LogVerbosity verbosity) {
  verbosity_storage() = verbosity;
  spdlog::set_level(chosen_level());
}

void remember_command_line(int argc, char** argv) {
  std::string text;
  for (int i = 0; i < argc; ++i) text += (i ? " " : "") + std::string(argv[i]);
  command_line_storage() = text;
}

std::string joined_command_line() {
  return command_line_storage();
}

double quantity_option(const std::string& text, const char* option, const char* unit) {
  std::string reason;
  const auto value = experiment::parse_quantity(text, unit, reason);
  if (!value || !std::isfinite(*value) || !(*value > 0)) {
    throw UserError(fmt::format("{} \"{}\": {}", option, text,
                                value ? std::string("must be finite and > 0") : reason),
                    kUsage);
  }
  return *value;
}

CLI::Validator finite_at_least(double minimum) {
  return CLI::Validator(
      [minimum](const std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || value < minimum) {
          return fmt::format("must be a finite number >= {:g} (got \"{}\")", minimum, text);
        }
        return {};
      },
      fmt::format("FINITE >= {:g}", minimum));
}

std::optional<std::string> recorded_origin(const exec::Workdir& workdir, const std::string& name) {
  if (!std::filesystem::exists(workdir.database())) return std::nullopt;
  try {
    return store::ResultsStore::open_read_only(workdir.database(), !exec::workdir_in_use(workdir))
        .experiment_origin(name);
  } catch (const store::SqliteError&) {
    return std::nullopt;
  }
}

}  // namespace gsx::cli

#include "cli/cli_support.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "cli/commands.hpp"

namespace gsx::cli {
namespace {

std::string& command_line_storage() {
  static std::string text;
  return text;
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
    sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(log_file.string()));
  }
  auto logger = std::make_shared<spdlog::logger>("gsx", sinks.begin(), sinks.end());
  logger->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%^%l%$] %v");
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

void remember_command_line(int argc, char** argv) {
  std::string text;
  for (int i = 0; i < argc; ++i) text += (i ? " " : "") + std::string(argv[i]);
  command_line_storage() = text;
}

std::string joined_command_line() {
  return command_line_storage();
}

}  // namespace gsx::cli

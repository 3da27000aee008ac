// `gsx status`: state, progress and ETA of each run and stage of a workdir.
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "exec/status_report.hpp"
#include "store/sqlite.hpp"

namespace gsx::cli {

void add_status_command(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand("status", "Show runs and stages of a workdir");
  struct Options {
    std::string workdir = "runs/quickstart";
    std::string experiment;
    bool all = false;
  };
  auto options = std::make_shared<Options>();
  command->add_option("--workdir,-w", options->workdir, "Workdir")->capture_default_str();
  command->add_option("--experiment", options->experiment,
                      "Experiment name (default: the newest in the workdir)");
  command->add_flag("--all,-a", options->all, "List done stages too");
  command->callback([options, &exit_code] {
    try {
      fmt::print("{}", exec::format_status(
                           exec::read_status(exec::Workdir{options->workdir}, options->experiment),
                           options->all));
    } catch (const std::runtime_error& e) {
      throw UserError(e.what(), kBadInput);
    }
    exit_code = kOk;
  });
}

}  // namespace gsx::cli

// `gsx validate EXPERIMENT.json...`: checks experiments and writes nothing.
#include <fmt/format.h>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "dag/plan.hpp"
#include "stages/physics_version.hpp"

namespace gsx::cli {

void add_validate_command(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand(
      "validate", "Check experiment files: every problem with its JSON path; writes nothing");
  auto files = std::make_shared<std::vector<std::string>>();
  command->add_option("experiments", *files, "Experiment JSON files")
      ->required()
      ->check(CLI::ExistingFile);
  command->callback([files, &exit_code] {
    std::string problems;
    for (const auto& file : *files) {
      try {
        const auto experiment = load_experiment_or_fail(file);
        const auto plan = dag::build_plan(experiment, stages::physics_version());
        fmt::print("{}: ok, experiment \"{}\": {} run(s), {} stage(s)\n", file, experiment.name,
                   experiment.runs.size(), plan.size());
        for (const auto& w : experiment.warnings) {
          fmt::print("{}: warning: {}: {}\n", file, w.path, w.reason);
        }
      } catch (const UserError& e) {
        problems += e.what();
      }
    }
    if (!problems.empty()) throw UserError(problems, kBadInput);
    exit_code = kOk;
  });
}

}  // namespace gsx::cli

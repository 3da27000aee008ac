// `gsx dag EXPERIMENT.json --format dot|text`: the stages an experiment expands to.
#include <fmt/format.h>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "dag/plan_format.hpp"
#include "stages/physics_version.hpp"

namespace gsx::cli {

void add_dag_command(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand("dag", "Print the DAG of stages of an experiment");
  struct Options {
    std::string file;
    std::string format = "text";
  };
  auto options = std::make_shared<Options>();
  command->add_option("experiment", options->file, "Experiment JSON (default: the quickstart)")
      ->check(CLI::ExistingFile);
  command->add_option("--format", options->format, "text or dot (GraphViz)")
      ->check(CLI::IsMember({"text", "dot"}))
      ->capture_default_str();
  command->callback([options, &exit_code] {
    const auto experiment = load_experiment_or_fail(options->file);
    const auto plan = dag::build_plan(experiment, stages::physics_version());
    fmt::print("{}", options->format == "dot" ? dag::format_plan_dot(plan, experiment)
                                              : dag::format_plan_text(plan, experiment));
    exit_code = kOk;
  });
}

}  // namespace gsx::cli

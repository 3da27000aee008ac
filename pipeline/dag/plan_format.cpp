#include "dag/plan_format.hpp"

#include <fmt/format.h>

namespace gsx::dag {

std::string describe_stage(const Stage& stage, const experiment::Experiment& experiment) {
  const Placement& first = stage.placements.front();
  if (stage.kind == StageKind::report) return "report";
  if (stage.placements.size() == 1) {
    return fmt::format("{} of {}", first.role, experiment.runs[first.run].label);
  }
  return fmt::format("{} of {} (+{} more runs)", first.role, experiment.runs[first.run].label,
                     stage.placements.size() - 1);
}

std::string format_plan_text(const Plan& plan, const experiment::Experiment& experiment) {
  std::string text = fmt::format("experiment {}: {} run(s), {} stage(s)\n", experiment.name,
                                 experiment.runs.size(), plan.size());
  for (const auto& stage : plan.stages()) {
    text += fmt::format("{}  {:<11} {}  threads={}", stage.key.substr(0, 12), kind_name(stage.kind),
                        describe_stage(stage, experiment), stage.threads);
    if (!stage.inputs.empty()) {
      text += "  <-";
      for (const auto& input : stage.inputs) text += " " + input.substr(0, 12);
    }
    text += "\n";
  }
  return text;
}

std::string format_plan_dot(const Plan& plan, const experiment::Experiment& experiment) {
  std::string dot =
      fmt::format("digraph \"{}\" {{\n  rankdir=LR;\n  node [shape=box];\n", experiment.name);
  for (const auto& stage : plan.stages()) {
    dot += fmt::format("  \"{}\" [label=\"{}\\n{}\"];\n", stage.key.substr(0, 12),
                       kind_name(stage.kind), describe_stage(stage, experiment));
    for (const auto& input : stage.inputs) {
      dot += fmt::format("  \"{}\" -> \"{}\";\n", input.substr(0, 12), stage.key.substr(0, 12));
    }
  }
  return dot + "}\n";
}

}  // namespace gsx::dag

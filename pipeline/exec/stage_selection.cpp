#include "exec/stage_selection.hpp"

#include <fmt/format.h>

#include <set>
#include <stdexcept>

#include "dag/plan_format.hpp"

namespace gsx::exec {
namespace {

constexpr std::size_t kShortestKeyPrefix = 6;

std::size_t find_stage(const dag::Plan& plan, const experiment::Experiment& experiment,
                       const std::string& selector) {
  std::vector<std::size_t> matches;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const auto& stage = plan.stage(i);
    const bool by_key = selector.size() >= kShortestKeyPrefix && stage.key.rfind(selector, 0) == 0;
    if (by_key || dag::describe_stage(stage, experiment) == selector) matches.push_back(i);
  }
  if (matches.size() == 1) return matches.front();
  if (matches.empty()) {
    throw std::invalid_argument(fmt::format(
        "--rerun {}: no stage of {} has this key prefix ({} characters or more) or this name "
        "(gsx status lists both)",
        selector, experiment.name, kShortestKeyPrefix));
  }
  throw std::invalid_argument(
      fmt::format("--rerun {}: {} stages match; give more of the key", selector, matches.size()));
}

}  // namespace

std::vector<std::size_t> stages_to_rerun(const dag::Plan& plan,
                                         const experiment::Experiment& experiment,
                                         const std::vector<std::string>& selectors) {
  std::set<std::size_t> chosen;
  std::vector<std::size_t> todo;
  for (const auto& selector : selectors) todo.push_back(find_stage(plan, experiment, selector));
  while (!todo.empty()) {
    const std::size_t i = todo.back();
    todo.pop_back();
    if (!chosen.insert(i).second) continue;
    for (const std::size_t d : plan.dependents(i)) todo.push_back(d);
  }
  return {chosen.begin(), chosen.end()};
}

}  // namespace gsx::exec

#pragma once
// `gsx run --dry-run`: for each stage, what a run would do and why - done (verified artifacts),
// new, invalidated (and by which parameter, against the newest earlier version of the same
// experiment in the workdir), or resumed, or recomputed because `gsx run --rerun` names it or
// one of its inputs (`rerun`, exec/stage_selection.hpp). Reads the workdir, writes nothing.
#include <string>
#include <vector>

#include "dag/plan.hpp"
#include "exec/workdir.hpp"
#include "stages/artifact_check.hpp"

namespace gsx::exec {

struct StageExplanation {
  std::size_t stage = 0;  // index in the plan
  std::string action;     // "done", "run", "ingest"
  std::string reason;     // "new", "invalidated: loading.confining_stress: 1e6 -> 2e6", ...
};

std::vector<StageExplanation> explain_plan(const dag::Plan& plan,
                                           const experiment::Experiment& experiment,
                                           const Workdir& workdir,
                                           const std::string& physics_version,
                                           stages::ArtifactCheck artifact_check,
                                           const std::vector<std::size_t>& rerun = {});
std::string format_explanation(const dag::Plan& plan, const experiment::Experiment& experiment,
                               const std::vector<StageExplanation>& explanation);

}  // namespace gsx::exec

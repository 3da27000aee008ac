#pragma once
// Stages a user names on the command line (`gsx run --rerun STAGE`): by the start of the stage
// key that `gsx status` shows (6 characters or more), or by the name it gives a stage
// ("shear/2 of sample=I", "report").
#include <cstddef>
#include <string>
#include <vector>

#include "dag/plan.hpp"
#include "experiment/experiment.hpp"

namespace gsx::exec {

// The indices of the stages `selectors` name, with every stage that depends on them (whose
// inputs they are, directly or not), in plan order. Throws std::invalid_argument naming a
// selector that matches no stage or is ambiguous.
std::vector<std::size_t> stages_to_rerun(const dag::Plan& plan,
                                         const experiment::Experiment& experiment,
                                         const std::vector<std::string>& selectors);

}  // namespace gsx::exec

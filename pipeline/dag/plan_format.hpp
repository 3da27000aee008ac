#pragma once
// The DAG as text for people (`gsx dag --format text`) or GraphViz DOT (`--format dot`).
#include <string>

#include "dag/plan.hpp"

namespace gsx::dag {

std::string format_plan_text(const Plan& plan, const experiment::Experiment& experiment);
std::string format_plan_dot(const Plan& plan, const experiment::Experiment& experiment);
// A stage's name for people: "shear/2 of sample=I" or "pack (3 runs)".
std::string describe_stage(const Stage& stage, const experiment::Experiment& experiment);

}  // namespace gsx::dag

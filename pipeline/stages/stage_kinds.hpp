#pragma once
// What runs each stage kind (dag::StageKind). The gsx binary registers the engine-backed kinds
// (pack, consolidate, shear, analyze, events, report); a test binary may register its own to
// exercise the executor without the physics. The parameters a kind reads are fixed by the plan
// (dag/plan.cpp, from layer/layer_config.hpp's paths), not here.
#include <map>
#include <string>
#include <vector>

#include "stages/stage_context.hpp"

namespace gsx::stages {

class StageKindRegistry {
 public:
  void set(dag::StageKind kind, StageFunction function) { kinds_[kind] = std::move(function); }
  const StageFunction* find(dag::StageKind kind) const;

 private:
  std::map<dag::StageKind, StageFunction> kinds_;
};

// The process-wide registry, holding the engine-backed kinds.
StageKindRegistry& stage_kinds();

}  // namespace gsx::stages

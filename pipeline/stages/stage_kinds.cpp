#include "stages/stage_kinds.hpp"

#include "stages/engine_stages.hpp"

namespace gsx::stages {

const StageFunction* StageKindRegistry::find(dag::StageKind kind) const {
  const auto it = kinds_.find(kind);
  return it == kinds_.end() ? nullptr : &it->second;
}

StageKindRegistry& stage_kinds() {
  static StageKindRegistry registry = [] {
    StageKindRegistry r;
    register_engine_stages(r);
    return r;
  }();
  return registry;
}

}  // namespace gsx::stages

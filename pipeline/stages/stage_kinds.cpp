#include "stages/stage_kinds.hpp"

#include "stages/engine_stages.hpp"

namespace gsx::stages {

const StageFunction* StageKindRegistry::find(const std::string& kind) const {
  const auto it = kinds_.find(kind);
  return it == kinds_.end() ? nullptr : &it->second;
}

std::vector<std::string> StageKindRegistry::names() const {
  std::vector<std::string> names;
  for (const auto& [name, function] : kinds_) names.push_back(name);
  return names;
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

#pragma once
// Stage kinds by name. The gsx binary registers the engine-backed kinds (pack, consolidate,
// shear, analyze, events, report); a test binary may register its own under the same names to
// exercise the executor without the physics.
#include <map>
#include <string>
#include <vector>

#include "stages/stage_context.hpp"

namespace gsx::stages {

class StageKindRegistry {
 public:
  void set(const std::string& kind, StageFunction function) { kinds_[kind] = std::move(function); }
  const StageFunction* find(const std::string& kind) const;
  std::vector<std::string> names() const;

 private:
  std::map<std::string, StageFunction> kinds_;
};

// The process-wide registry, holding the engine-backed kinds.
StageKindRegistry& stage_kinds();

}  // namespace gsx::stages

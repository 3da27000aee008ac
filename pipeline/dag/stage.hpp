#pragma once
// A stage of the DAG: a pure function of its kind, canonical parameters, input stages and the
// engine's physics version (DESIGN.md, Stages, keys and resume).
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gsx::dag {

// import: a run of another engine (LIGGGHTS) brought in; it takes the place of pack,
// consolidate and shear (stages/import_stage.cpp).
enum class StageKind { pack, consolidate, shear, analyze, events, report, import };

std::string_view kind_name(StageKind kind);
std::optional<StageKind> parse_kind(std::string_view name);

// Where a stage appears: run index in the experiment and the stage's role there
// ("pack", "consolidate", "shear/2", "analyze/2", "events", "report"; "import" for an imported
// run).
struct Placement {
  std::size_t run = 0;
  std::string role;
};

struct Stage {
  std::string key;  // 64 hex digits
  StageKind kind = StageKind::pack;
  nlohmann::json params;
  std::vector<std::string> inputs;  // keys, in the order the stage reads them
  int threads = 1;
  std::vector<Placement> placements;
};

// SHA-256 over kind, canonical parameters, input keys and physics version, each length-prefixed
// so that no two different tuples hash the same text.
std::string stage_key(StageKind kind, const nlohmann::json& params,
                      const std::vector<std::string>& inputs, std::string_view physics_version);

}  // namespace gsx::dag

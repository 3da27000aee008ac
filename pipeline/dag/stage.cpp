#include "dag/stage.hpp"

#include <array>

#include "util/sha256.hpp"

namespace gsx::dag {
namespace {

constexpr std::array<std::string_view, 7> kKindNames{"pack",   "consolidate", "shear", "analyze",
                                                     "events", "report",      "import"};

void add_field(util::Sha256& hash, std::string_view field) {
  const std::string length = std::to_string(field.size()) + ":";
  hash.update(length);
  hash.update(field);
}

}  // namespace

std::string_view kind_name(StageKind kind) {
  return kKindNames[static_cast<std::size_t>(kind)];
}

std::optional<StageKind> parse_kind(std::string_view name) {
  for (std::size_t i = 0; i < kKindNames.size(); ++i) {
    if (kKindNames[i] == name) return static_cast<StageKind>(i);
  }
  return std::nullopt;
}

std::string stage_key(StageKind kind, const nlohmann::json& params,
                      const std::vector<std::string>& inputs, std::string_view physics_version) {
  util::Sha256 hash;
  add_field(hash, kind_name(kind));
  add_field(hash, params.dump());
  add_field(hash, std::to_string(inputs.size()));
  for (const auto& input : inputs) add_field(hash, input);
  add_field(hash, physics_version);
  return hash.hex_digest();
}

}  // namespace gsx::dag

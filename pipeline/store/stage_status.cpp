#include "store/stage_status.hpp"

#include <array>

namespace gsx::store {
namespace {

constexpr std::array<std::string_view, 5> kNames{"pending", "running", "done", "failed", "skipped"};

}  // namespace

std::string_view status_name(StageStatus status) {
  return kNames[static_cast<std::size_t>(status)];
}

std::optional<StageStatus> parse_status(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<StageStatus>(i);
  }
  return std::nullopt;
}

}  // namespace gsx::store

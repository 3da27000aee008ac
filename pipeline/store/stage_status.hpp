#pragma once
// The state of a stage in the store (the stages table's status column), one vocabulary for the
// store and the executor: pending (to run, or waiting for its inputs), running, done, failed,
// skipped (an input failed).
#include <optional>
#include <string_view>

namespace gsx::store {

enum class StageStatus { pending, running, done, failed, skipped };

std::string_view status_name(StageStatus status);
std::optional<StageStatus> parse_status(std::string_view name);

}  // namespace gsx::store

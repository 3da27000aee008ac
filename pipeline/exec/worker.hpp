#pragma once
// The worker entry point: `gsx worker --stage DIR` runs the one stage described by
// DIR/stage.json and exits. Every executor starts stages this way (the local one as child
// processes; a cluster executor can submit the same command), so a crashing stage cannot take
// the orchestrator down. The worker writes only inside DIR; the orchestrator ingests its manifest.
#include <filesystem>
#include <string>

#include "stages/stage_kinds.hpp"

namespace gsx::exec {

// Exit codes of a worker.
inline constexpr int kWorkerDone = 0;
inline constexpr int kWorkerFailed = 1;
inline constexpr int kWorkerInterrupted = 130;  // stopped by SIGINT/SIGTERM after checkpointing

// Refuses (kWorkerFailed) a stage whose stage.json names another physics version than
// `physics_version`, this build's: another build or CPU could give other bits (docs/cluster.md).
int run_worker(const std::filesystem::path& stage_dir, const stages::StageKindRegistry& kinds,
               const std::string& physics_version, const std::string& command_line);

}  // namespace gsx::exec

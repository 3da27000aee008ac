#include "cli/run_summary.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "cli/commands.hpp"

namespace gsx::cli {

int log_run_summary(const experiment::Experiment& experiment, const exec::RunSummary& summary,
                    const exec::Workdir& workdir) {
  spdlog::info("{}: {} of {} stage(s) done, {} failed, {} skipped, {} pending{}{}", experiment.name,
               summary.done, summary.total, summary.failed, summary.skipped, summary.pending,
               summary.queued ? fmt::format(", {} queued on SLURM", summary.queued) : "",
               summary.recomputed ? fmt::format(", {} recomputed", summary.recomputed) : "");
  spdlog::info("database: {}", workdir.database().string());
  for (const auto& f : summary.failures) {
    spdlog::error("stage {} ({}) failed with exit code {}; log: {}", f.name, f.key.substr(0, 12),
                  f.exit_code, f.log_path);
  }
  if (summary.queued > 0) {
    spdlog::info(
        "the jobs run without gsx: `gsx status -w {0}` shows them, `gsx run` again ingests "
        "what finished, `gsx cancel -w {0}` stops them",
        workdir.root.string());
  }
  if (summary.interrupted && summary.queued == 0) {
    spdlog::warn("interrupted; run the same command again to resume");
    return kInterrupted;
  }
  return summary.failed > 0 ? kFailure : kOk;
}

}  // namespace gsx::cli

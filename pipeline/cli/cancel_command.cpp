// `gsx cancel --workdir W`: cancels the SLURM jobs of a workdir's unfinished stages. A running
// shear stage gets SIGTERM and checkpoints; `gsx run` later resubmits what is not done.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/commands.hpp"
#include "exec/slurm_job_record.hpp"
#include "exec/slurm_scheduler.hpp"
#include "exec/workdir.hpp"

namespace gsx::cli {

void add_cancel_command(CLI::App& app, int& exit_code) {
  auto* command =
      app.add_subcommand("cancel", "Cancel the SLURM jobs of a workdir (submitted by gsx run)");
  auto workdir = std::make_shared<std::string>();
  command->add_option("--workdir,-w", *workdir, "Workdir")->required();
  command->callback([workdir, &exit_code] {
    const exec::Workdir dir{*workdir};
    if (!std::filesystem::is_directory(dir.root)) {
      throw UserError(fmt::format("--workdir {}: no such directory", dir.root.string()), kUsage);
    }
    const exec::SlurmScheduler scheduler;
    std::vector<std::string> live;
    try {
      exec::rebuild_unreadable_slurm_jobs(dir.stages(), scheduler);
      const auto recorded = exec::unfinished_slurm_jobs(dir.stages());
      if (recorded.empty()) {
        fmt::print("no SLURM job of an unfinished stage is recorded in {}\n", dir.root.string());
        exit_code = kOk;
        return;
      }
      const auto states = scheduler.job_states();
      for (const auto& [key, record] : recorded) {
        const auto state = states.find(record.job_id);
        if (state != states.end() && exec::slurm_state_is_live(state->second)) {
          live.push_back(record.job_id);
        }
      }
      scheduler.cancel(live);
    } catch (const exec::SchedulerMissing& e) {
      throw UserError(e.what(), kEnvironment);
    } catch (const exec::SchedulerUnavailable& e) {
      throw UserError(e.what(), kFailure);
    }
    if (live.empty()) {
      fmt::print("no job of {} is queued or running\n", dir.root.string());
    } else {
      fmt::print("cancelled {} job(s): {}\n", live.size(), fmt::join(live, " "));
    }
    exit_code = kOk;
  });
}

}  // namespace gsx::cli

// `gsx run [EXPERIMENT.json]`: run or resume an experiment in a workdir.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/run_summary.hpp"
#include "exec/child_process.hpp"
#include "exec/cpu_allocation.hpp"
#include "exec/local_executor.hpp"
#include "exec/plan_explanation.hpp"
#include "exec/run_experiment.hpp"
#include "exec/slurm_executor.hpp"
#include "exec/slurm_job_record.hpp"
#include "exec/stage_selection.hpp"
#include "stages/physics_version.hpp"

namespace gsx::cli {
namespace {

// Stages of this workdir still queued or running as SLURM jobs would run twice if the local
// executor started them too. Where no scheduler answers (a laptop after an rsync), none is.
void refuse_if_queued_on_slurm(const exec::Workdir& workdir) {
  std::map<std::string, std::string> states;
  std::map<std::string, exec::SlurmJobRecord> recorded;
  try {
    const exec::SlurmScheduler scheduler;
    exec::rebuild_unreadable_slurm_jobs(workdir.stages(), scheduler);
    recorded = exec::unfinished_slurm_jobs(workdir.stages());
    if (recorded.empty()) return;
    states = scheduler.job_states();
  } catch (const exec::SchedulerUnavailable&) {
    return;
  }
  std::vector<std::string> live;
  for (const auto& [key, record] : recorded) {
    const auto state = states.find(record.job_id);
    if (state != states.end() && exec::slurm_state_is_live(state->second)) {
      live.push_back(record.job_id);
    }
  }
  if (live.empty()) return;
  throw UserError(
      fmt::format("{} stage(s) of {} are queued or running on SLURM (jobs {}): run "
                  "with --executor slurm, or gsx cancel -w {} first",
                  live.size(), workdir.root.string(), fmt::join(live, " "), workdir.root.string()),
      kLocked);
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand(
      "run", "Run or resume an experiment (default: the embedded quickstart) in a workdir");
  struct Options {
    std::string file;
    std::string workdir;
    int jobs = exec::available_cpus();
    int retries = 0;
    bool dry_run = false;
    bool verify = false;
    std::string progress = "auto";
    std::string executor;
    bool follow = false;
    std::vector<std::string> rerun;
  };
  auto options = std::make_shared<Options>();
  command->add_option("experiment", options->file, "Experiment JSON (default: the quickstart)")
      ->check(CLI::ExistingFile);
  command->add_option("--workdir,-w", options->workdir,
                      "Directory for stages and the database (default: runs/<experiment name>)");
  command
      ->add_option("--jobs,-j", options->jobs,
                   "Cores to use for concurrent stages (local executor; default: the CPUs this "
                   "process may use)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--retries", options->retries, "Times a failed stage is tried again")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_flag("--dry-run,-n", options->dry_run,
                    "List what would run and why (new, done, invalidated by which parameter)");
  command->add_flag("--verify", options->verify,
                    "Hash every artifact of the done stages (default: only files whose size, "
                    "mtime, ctime or inode changed since they were last hashed)");
  command
      ->add_option("--progress", options->progress,
                   "bar (redrawn line), log (periodic lines) or auto (bar on a terminal)")
      ->check(CLI::IsMember({"auto", "bar", "log"}))
      ->capture_default_str();
  command
      ->add_option("--executor", options->executor,
                   "local or slurm (default: the experiment's execution.executor, else local)")
      ->check(CLI::IsMember({"local", "slurm"}));
  command->add_flag("--follow,-f", options->follow,
                    "slurm: stay until every job has ended, ingesting as they finish (default: "
                    "submit and return)");
  command->add_option("--rerun", options->rerun,
                      "Recompute this stage and every stage that depends on it, from their start: "
                      "a key prefix (6 characters or more) or a name as gsx status shows them; "
                      "may be repeated");
  command->callback([options, &exit_code] {
    const auto experiment = load_experiment_or_fail(options->file);
    // Absolute: workers start in their stage directory (sbatch --chdir), not here.
    const exec::Workdir workdir{std::filesystem::absolute(
        options->workdir.empty() ? default_workdir(experiment)
                                 : std::filesystem::path(options->workdir))};
    const std::string version = stages::physics_version();
    const auto plan = dag::build_plan(experiment, version);
    std::vector<std::size_t> rerun;
    try {
      rerun = exec::stages_to_rerun(plan, experiment, options->rerun);
    } catch (const std::invalid_argument& e) {
      throw UserError(e.what(), kUsage);
    }
    if (recorded_origin(workdir, experiment.name) == "import") {
      throw UserError(fmt::format("experiment {}: {} holds a LIGGGHTS import of that name (gsx "
                                  "import); rename the experiment or run it in another workdir",
                                  experiment.name, workdir.root.string()),
                      kBadInput);
    }
    const auto artifact_check = options->verify ? stages::ArtifactCheck::every_byte
                                                : stages::ArtifactCheck::unchanged_files_trusted;
    if (options->dry_run) {
      fmt::print(
          "{}", exec::format_explanation(
                    plan, experiment,
                    exec::explain_plan(plan, experiment, workdir, version, artifact_check, rerun)));
      exit_code = kOk;
      return;
    }
    std::filesystem::create_directories(workdir.root);
    set_up_logging(workdir.log_file());
    for (const auto& w : experiment.warnings) spdlog::warn("{}: {}", w.path, w.reason);
    const std::string executor_name =
        options->executor.empty() ? experiment.executor : options->executor;
    exec::RunOptions run_options;
    run_options.retries = options->retries;
    run_options.terminal =
        options->progress == "bar" || (options->progress == "auto" && ::isatty(STDERR_FILENO));
    run_options.physics_version = version;
    run_options.rerun = rerun;
    run_options.artifact_check = artifact_check;
    const std::vector<std::string> worker{exec::current_executable().string(), "worker"};
    std::unique_ptr<exec::Executor> executor;
    if (executor_name == "slurm") {
      executor = std::make_unique<exec::SlurmExecutor>(experiment.slurm, worker);
      run_options.follow = options->follow;
    } else {
      refuse_if_queued_on_slurm(workdir);
      executor = std::make_unique<exec::LocalExecutor>(options->jobs, worker);
    }
    exec::RunSummary summary;
    try {
      summary = exec::run_experiment(experiment, plan, workdir, run_options, *executor);
    } catch (const exec::WorkdirLocked& e) {
      throw UserError(e.what(), kLocked);
    } catch (const exec::SchedulerMissing& e) {
      throw UserError(e.what() + std::string("; nothing was submitted"), kEnvironment);
    } catch (const exec::SchedulerUnavailable& e) {
      throw UserError(e.what() + std::string("; nothing more was submitted"), kFailure);
    }
    exit_code = log_run_summary(experiment, summary, workdir);
  });
}

}  // namespace gsx::cli

// `gsx run [EXPERIMENT.json]`: run or resume an experiment in a workdir.
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <thread>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "exec/child_process.hpp"
#include "exec/plan_explanation.hpp"
#include "exec/run_experiment.hpp"
#include "stages/physics_version.hpp"

namespace gsx::cli {

void add_run_command(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand(
      "run", "Run or resume an experiment (default: the embedded quickstart) in a workdir");
  struct Options {
    std::string file;
    std::string workdir;
    int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    int retries = 0;
    bool dry_run = false;
    std::string progress = "auto";
  };
  auto options = std::make_shared<Options>();
  command->add_option("experiment", options->file, "Experiment JSON (default: the quickstart)")
      ->check(CLI::ExistingFile);
  command->add_option("--workdir,-w", options->workdir,
                      "Directory for stages and the database (default: runs/<experiment name>)");
  command->add_option("--jobs,-j", options->jobs, "Cores to use for concurrent stages")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--retries", options->retries, "Times a failed stage is tried again")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_flag("--dry-run,-n", options->dry_run,
                    "List what would run and why (new, done, invalidated by which parameter)");
  command
      ->add_option("--progress", options->progress,
                   "bar (redrawn line), log (periodic lines) or auto (bar on a terminal)")
      ->check(CLI::IsMember({"auto", "bar", "log"}))
      ->capture_default_str();
  command->callback([options, &exit_code] {
    const auto experiment = load_experiment_or_fail(options->file);
    const exec::Workdir workdir{options->workdir.empty() ? default_workdir(experiment)
                                                         : std::filesystem::path(options->workdir)};
    const std::string version = stages::physics_version();
    const auto plan = dag::build_plan(experiment, version);
    if (options->dry_run) {
      fmt::print("{}",
                 exec::format_explanation(plan, experiment,
                                          exec::explain_plan(plan, experiment, workdir, version)));
      exit_code = kOk;
      return;
    }
    std::filesystem::create_directories(workdir.root);
    set_up_logging(workdir.log_file());
    for (const auto& w : experiment.warnings) spdlog::warn("{}: {}", w.path, w.reason);
    exec::RunOptions run_options;
    run_options.jobs = options->jobs;
    run_options.retries = options->retries;
    run_options.worker_command = {exec::current_executable().string(), "worker"};
    run_options.terminal =
        options->progress == "bar" || (options->progress == "auto" && ::isatty(STDERR_FILENO));
    run_options.physics_version = version;
    exec::RunSummary summary;
    try {
      summary = exec::run_experiment(experiment, plan, workdir, run_options);
    } catch (const exec::WorkdirLocked& e) {
      throw UserError(e.what(), kLocked);
    }
    spdlog::info("{}: {} of {} stage(s) done, {} failed, {} skipped, {} pending{}", experiment.name,
                 summary.done, summary.total, summary.failed, summary.skipped, summary.pending,
                 summary.recomputed ? fmt::format(", {} recomputed", summary.recomputed) : "");
    spdlog::info("database: {}", workdir.database().string());
    if (summary.interrupted) {
      spdlog::warn("interrupted; run the same command again to resume");
      exit_code = kInterrupted;
    } else if (summary.failed > 0) {
      for (const auto& f : summary.failures) {
        spdlog::error("stage {} ({}) failed with exit code {}; log: {}", f.name,
                      f.key.substr(0, 12), f.exit_code, f.log_path);
      }
      exit_code = kFailure;
    } else {
      exit_code = kOk;
    }
  });
}

}  // namespace gsx::cli

#include "exec/status_report.hpp"

#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>

#include "exec/progress_display.hpp"
#include "exec/slurm_job_record.hpp"
#include "exec/slurm_scheduler.hpp"
#include "stages/manifest.hpp"
#include "stages/stage_context.hpp"
#include "store/results_store.hpp"
#include "util/atomic_file.hpp"

namespace gsx::exec {
namespace {

void add_progress(const Workdir& workdir, StageStatusLine& line) {
  try {
    const auto j = nlohmann::json::parse(
        util::read_text_file(workdir.stage(line.key) / stages::kProgressFile));
    line.progress = j.at("fraction").get<double>();
    line.eta_seconds = eta_seconds(line.progress, j.at("elapsed_seconds").get<double>());
  } catch (const std::exception&) {
    // Not started writing progress yet.
  }
}

// What SLURM says of the jobs recorded in the stage directories, asked once (empty when there are
// none or the scheduler cannot answer).
class SlurmView {
 public:
  explicit SlurmView(const Workdir& workdir) : jobs_(unfinished_slurm_jobs(workdir.stages())) {
    if (jobs_.empty()) return;
    try {
      states_ = SlurmScheduler().job_states();
    } catch (const SchedulerUnavailable&) {
      answered_ = false;
    }
  }
  // Sets status and where of a stage that has a job; false when it has none.
  bool describe(StageStatusLine& line) const {
    const auto job = jobs_.find(line.key);
    if (job == jobs_.end()) return false;
    const std::string& id = job->second.job_id;
    const auto state = states_.find(id);
    const std::string scheduler_state = !answered_               ? "?"
                                        : state == states_.end() ? "FORGOTTEN"
                                                                 : state->second;
    line.where = fmt::format("slurm job {} {}", id, scheduler_state);
    line.status = scheduler_state == "PENDING"           ? "queued"
                  : scheduler_state == "RUNNING"         ? "running"
                  : slurm_state_is_live(scheduler_state) ? "queued"
                                                         : "ended";  // resubmitted by gsx run
    return true;
  }

 private:
  std::map<std::string, SlurmJobRecord> jobs_;
  std::map<std::string, std::string> states_;
  bool answered_ = true;
};

}  // namespace

WorkdirStatus read_status(const Workdir& workdir, const std::string& experiment_name) {
  WorkdirStatus status;
  status.run_active = workdir_in_use(workdir);
  auto store = store::ResultsStore::open_read_only(workdir.database(), !status.run_active);
  auto& db = store.database();
  auto experiment = db.prepare(
      "SELECT experiment_id, name, last_run_at FROM experiments WHERE ?1 = '' OR name = ?1 "
      "ORDER BY last_run_at DESC, experiment_id DESC LIMIT 1");
  experiment.bind(1, experiment_name);
  if (!experiment.step()) {
    throw std::runtime_error(experiment_name.empty()
                                 ? "no experiment recorded in " + workdir.root.string()
                                 : "no experiment named " + experiment_name + " in " +
                                       workdir.root.string());
  }
  const std::int64_t id = experiment.column_int(0);
  status.experiment = experiment.column_text(1);
  status.last_run_at = experiment.column_text(2);
  auto rows = db.prepare(
      "SELECT r.run_id, r.run_label, rs.role, s.stage_key, s.kind, s.status, s.attempts, "
      "s.progress, s.host, s.pid, s.error_text FROM runs r "
      "JOIN run_stages rs ON rs.run_id = r.run_id JOIN stages s ON s.stage_key = rs.stage_key "
      "WHERE r.experiment_id = ? ORDER BY r.run_id, s.rowid");
  rows.bind(1, id);
  std::map<std::int64_t, std::size_t> run_index;
  const SlurmView slurm(workdir);
  while (rows.step()) {
    const std::int64_t run_id = rows.column_int(0);
    auto [it, inserted] = run_index.emplace(run_id, status.runs.size());
    if (inserted) {
      status.runs.emplace_back();
      status.runs.back().label = rows.column_text(1);
    }
    RunStatus& run = status.runs[it->second];
    StageStatusLine line;
    line.role = rows.column_text(2);
    line.key = rows.column_text(3);
    line.kind = rows.column_text(4);
    line.status = rows.column_text(5);
    line.attempts = static_cast<int>(rows.column_int(6));
    line.progress = rows.is_null(7) ? 0.0 : rows.column_double(7);
    if (line.status != "done" &&
        std::filesystem::exists(workdir.stage(line.key) / stages::kManifestFile)) {
      line.status = "finished";  // its manifest is written; the next gsx run ingests it
    } else if (line.status != "done" && slurm.describe(line)) {
      if (line.status == "running") add_progress(workdir, line);
    } else if (line.status == "running") {
      if (!status.run_active) {
        line.status = "stale";  // its gsx run is gone; the next run resets it
      } else {
        line.where = fmt::format("{}:{}", rows.column_text(8), rows.column_int(9));
        add_progress(workdir, line);
        run.eta_seconds = std::max(run.eta_seconds, line.eta_seconds);
      }
    }
    if (!rows.is_null(10)) {
      const std::string error = rows.column_text(10);
      line.error = error.substr(0, error.find('\n'));
    }
    ++run.total;
    run.done += line.status == "done";
    run.running += line.status == "running";
    run.failed += line.status == "failed";
    run.skipped += line.status == "skipped";
    run.stages.push_back(std::move(line));
  }
  for (auto& run : status.runs) {
    run.state = run.done == run.total ? "done"
                : run.failed > 0      ? "failed"
                : run.running > 0     ? "running"
                : run.done > 0        ? "partial"
                                      : "pending";
  }
  return status;
}

std::string format_status(const WorkdirStatus& status, bool all_stages) {
  std::string text =
      fmt::format("experiment {} (last run {}){}\n", status.experiment, status.last_run_at,
                  status.run_active ? ", gsx run active" : ", no gsx run active");
  std::size_t width = 3;
  for (const auto& run : status.runs) width = std::max(width, run.label.size());
  text += fmt::format("{:<{}}  {:>11}  {:<8}  {}\n", "run", width, "stages done", "state", "ETA");
  for (const auto& run : status.runs) {
    text += fmt::format("{:<{}}  {:>5}/{:<5}  {:<8}  {}\n", run.label, width, run.done, run.total,
                        run.state, run.running ? format_duration(run.eta_seconds) : "-");
  }
  bool header = false;
  for (const auto& run : status.runs) {
    for (const auto& s : run.stages) {
      if (!all_stages && s.status == "done") continue;
      if (!header) {
        text += fmt::format("\n{:<12}  {:<11}  {:<14}  {:<8}  {:>8}  {:>8}  {:>8}  {}\n", "stage",
                            "kind", "role", "status", "attempts", "progress", "ETA",
                            "run / where / error");
        header = true;
      }
      text += fmt::format("{:<12}  {:<11}  {:<14}  {:<8}  {:>8}  {:>7.0f}%  {:>8}  {}\n",
                          s.key.substr(0, 12), s.kind, s.role, s.status, s.attempts,
                          100.0 * (s.status == "done" ? 1.0 : s.progress),
                          s.status == "running" ? format_duration(s.eta_seconds) : "-",
                          run.label + (s.where.empty() ? "" : " " + s.where) +
                              (s.error.empty() ? "" : ": " + s.error));
    }
  }
  return text;
}

}  // namespace gsx::exec

#pragma once
// The results database of a workdir (<workdir>/gsx.sqlite): experiments, runs, stages and their
// provenance, and the rows each stage produced. Only the orchestrating gsx process writes it; each
// stage's results arrive in one transaction together with its status, so a kill at any moment
// leaves either all of a stage's rows or none.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "dag/plan.hpp"
#include "experiment/experiment.hpp"
#include "stages/manifest.hpp"
#include "store/sqlite.hpp"
#include "store/stage_status.hpp"

namespace gsx::store {

struct StageRecord {
  std::string key;
  std::string kind;
  StageStatus status = StageStatus::pending;
  int attempts = 0;
  std::optional<double> progress;
  std::optional<std::string> host;
  std::optional<std::int64_t> pid;
  std::optional<std::string> started_at;
  std::optional<std::string> finished_at;
  std::optional<double> wall_seconds;
  std::optional<std::string> error_text;
  std::optional<std::string> log_path;
};

// The same stage role in the newest earlier version of an experiment, in the run of the same
// label or else at the same position (for "invalidated by").
struct PreviousStage {
  std::string key;
  std::string params_json;
  std::string physics_version;
  std::vector<std::string> inputs;
};

class ResultsStore {
 public:
  // Creates the file if needed, applies migrations, WAL (rollback journal on network filesystems).
  static ResultsStore open_for_writing(const std::filesystem::path& path);
  // `unchanging`: no gsx run owns the workdir (exec::workdir_in_use), so the file is read as
  // immutable: nothing is created beside it and read-only media work.
  static ResultsStore open_read_only(const std::filesystem::path& path, bool unchanging = false);

  Database& database() { return db_; }

  std::int64_t record_experiment(const experiment::Experiment& experiment, const std::string& now);
  // Where the experiments named `name` came from: "import" (gsx import) or "file" (gsx run of an
  // experiment file); std::nullopt when the store has none of that name. A name is one kind's
  // in a workdir: status, report and the reader would show one in the other's place.
  std::optional<std::string> experiment_origin(const std::string& name);
  // Inserts or updates each run; returns their run_ids in the experiment's order.
  std::vector<std::int64_t> record_runs(std::int64_t experiment_id,
                                        const experiment::Experiment& experiment);
  // New stages become pending; run_stages point every role at its current stage.
  void record_plan(const dag::Plan& plan, const std::vector<std::int64_t>& run_ids,
                   const std::string& physics_version, const std::string& workdir_relative_stages);

  void mark_running(const std::string& key, std::int64_t pid, const std::string& host,
                    const std::string& now);
  void mark_status(const std::string& key, StageStatus status,
                   const std::optional<std::string>& error_text = std::nullopt);
  void set_progress(const std::string& key, double fraction);
  // In one transaction: the stage's rows (replacing any earlier ones), artifacts, provenance and
  // status done. Returns the number of result rows ingested.
  // Its provenance is the manifest's worker report, with exit status 0.
  std::size_t ingest(const std::filesystem::path& stage_dir, const stages::Manifest& manifest,
                     const experiment::Experiment& experiment, std::optional<std::int64_t> seed);

  std::unordered_map<std::string, StageRecord> stage_records();
  // The analyze stages, of every experiment recorded in the workdir, that read stage `key`, and
  // how many of them are not done (exec/snapshot_pruning.hpp prunes only when none is).
  struct AnalysisReaders {
    std::int64_t total = 0;
    std::int64_t not_done = 0;
  };
  AnalysisReaders analysis_readers(const std::string& key);
  std::optional<PreviousStage> previous_stage(const std::string& experiment_name,
                                              const std::string& current_hash,
                                              const std::string& run_label, std::size_t run_index,
                                              const std::string& role);

 private:
  explicit ResultsStore(Database db) : db_(std::move(db)) {}
  Database db_;
};

// Rows of a tab-separated file (header = column names) into `table`, each with the stage key.
// Empty fields are NULL; numbers are bound as integers or doubles. Returns the row count.
std::size_t ingest_table_rows(Database& db, const std::string& table, const std::string& stage_key,
                              const std::filesystem::path& tsv);

}  // namespace gsx::store

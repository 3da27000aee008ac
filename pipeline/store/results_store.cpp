#include "store/results_store.hpp"

#include <spdlog/spdlog.h>
#include <sys/vfs.h>

#include <cerrno>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <set>

#include "store/build_info.hpp"
#include "store/schema_migrations.hpp"

namespace gsx::store {
namespace {

// Filesystems where SQLite's WAL (shared memory) is unsafe: NFS, SMB/CIFS, Lustre, GPFS, FUSE.
bool on_network_filesystem(const std::filesystem::path& directory) {
  struct statfs info {};
  if (::statfs(directory.c_str(), &info) != 0) return false;
  const auto type = static_cast<unsigned long>(info.f_type);
  return type == 0x6969 || type == 0x517B || type == 0xFF534D42 || type == 0xFE534D42 ||
         type == 0x0BD00BD0 || type == 0x47504653 || type == 0x65735546;
}

const std::set<std::string> kResultTables{
    "time_series",     "network_measures",  "particle_snapshots", "slip_events",
    "slip_statistics", "slip_event_scores", "epoch_statistics",   "epoch_profiles",
    "stick_trends",    "precursor_skill",   "precursor_roc"};

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t tab = line.find('\t', start);
    fields.push_back(
        line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) return fields;
    start = tab + 1;
  }
}

void bind_field(Statement& statement, int index, const std::string& field) {
  if (field.empty()) {
    statement.bind_null(index);
    return;
  }
  char* end = nullptr;
  errno = 0;
  const long long integer = std::strtoll(field.c_str(), &end, 10);
  if (*end == '\0' && errno == 0) {
    statement.bind(index, static_cast<std::int64_t>(integer));
    return;
  }
  const double real = std::strtod(field.c_str(), &end);
  if (*end == '\0') {
    statement.bind(index, real);
  } else {
    statement.bind(index, field);
  }
}

std::optional<std::string> optional_text(Statement& s, int column) {
  if (s.is_null(column)) return std::nullopt;
  return s.column_text(column);
}

// What SQLite's quick_check finds wrong with an existing database ("ok" when nothing), or why
// it cannot even be read as one ("file is not a database").
std::string quick_check(const std::filesystem::path& path) {
  try {
    Database db(path, Database::Mode::read_write_create);
    Statement check = db.prepare("PRAGMA quick_check(5)");
    std::string found;
    while (check.step()) found += (found.empty() ? "" : "; ") + check.column_text(0);
    return found;
  } catch (const SqliteError& error) {
    return error.what();
  }
}

// A damaged database is kept beside the workdir's new one, with its journal files, for a
// post-mortem; the stage directories (manifests and artifacts) hold every result it held.
void set_aside_damaged(const std::filesystem::path& path, const std::string& found) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  const std::filesystem::path kept = path.string() + ".damaged-" + stamp;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
    const std::filesystem::path file = path.string() + suffix;
    if (std::filesystem::exists(file)) std::filesystem::rename(file, kept.string() + suffix);
  }
  spdlog::warn(
      "the results database {} is damaged (quick_check: {}); kept as {}, and rebuilt "
      "from the stage directories",
      path.string(), found, kept.string());
}

}  // namespace

ResultsStore ResultsStore::open_for_writing(const std::filesystem::path& path) {
  if (std::filesystem::exists(path)) {
    const std::string found = quick_check(path);
    if (found != "ok") set_aside_damaged(path, found);
  }
  Database db(path, Database::Mode::read_write_create);
  if (on_network_filesystem(path.parent_path())) {
    db.execute("PRAGMA journal_mode = DELETE");
    db.execute("PRAGMA synchronous = FULL");
  } else {
    db.execute("PRAGMA journal_mode = WAL");
    db.execute("PRAGMA synchronous = NORMAL");
  }
  db.execute("PRAGMA foreign_keys = ON");
  migrate(db);
  return ResultsStore(std::move(db));
}

ResultsStore ResultsStore::open_read_only(const std::filesystem::path& path, bool unchanging) {
  if (!std::filesystem::exists(path)) {
    throw SqliteError("no results database at " + path.string());
  }
  // Commits a killed run left in the write-ahead log are not in the file itself: an immutable read
  // would not see them.
  std::error_code no_log;
  const auto log_bytes = std::filesystem::file_size(path.string() + "-wal", no_log);
  if (!no_log && log_bytes > 0) unchanging = false;
  Database db(path, unchanging ? Database::Mode::read_only_unchanging : Database::Mode::read_only);
  if (db.user_version() > current_schema_version()) {
    throw SqliteError("the database at " + path.string() + " is newer than this gsx");
  }
  return ResultsStore(std::move(db));
}

std::optional<std::string> ResultsStore::experiment_origin(const std::string& name) {
  Statement s = db_.prepare(
      "SELECT max(source LIKE 'gsx import %') FROM experiments WHERE name = ?1 HAVING count(*) > "
      "0");
  s.bind(1, name);
  if (!s.step()) return std::nullopt;
  return s.column_int(0) != 0 ? "import" : "file";
}

std::int64_t ResultsStore::record_experiment(const experiment::Experiment& experiment,
                                             const std::string& now) {
  Statement upsert = db_.prepare(
      "INSERT INTO experiments (name, experiment_hash, canonical_json, source, first_run_at, "
      "last_run_at) VALUES (?1, ?2, ?3, ?4, ?5, ?5) ON CONFLICT (experiment_hash) DO UPDATE SET "
      "last_run_at = excluded.last_run_at, source = excluded.source");
  upsert.bind(1, experiment.name)
      .bind(2, experiment.hash)
      .bind(3, experiment.canonical.dump())
      .bind(4, experiment.source)
      .bind(5, now);
  upsert.run();
  Statement select = db_.prepare("SELECT experiment_id FROM experiments WHERE experiment_hash = ?");
  select.bind(1, experiment.hash);
  select.step();
  return select.column_int(0);
}

std::vector<std::int64_t> ResultsStore::record_runs(std::int64_t experiment_id,
                                                    const experiment::Experiment& experiment) {
  Transaction transaction(db_);
  Statement upsert = db_.prepare(
      "INSERT INTO runs (experiment_id, run_label, sample_label, protocol, confining_stress, "
      "normal_force, shear_velocity, n_particles, seed, lx, ly, lz, config_json) VALUES (?1, ?2, "
      "?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13) ON CONFLICT (experiment_id, run_label) DO "
      "UPDATE SET config_json = excluded.config_json");
  Statement select =
      db_.prepare("SELECT run_id FROM runs WHERE experiment_id = ? AND run_label = ?");
  std::vector<std::int64_t> ids;
  for (const auto& run : experiment.runs) {
    upsert.bind(1, experiment_id)
        .bind(2, run.label)
        .bind(3, run.sample_label)
        .bind(4, run.protocol)
        .bind(5, run.confining_stress)
        .bind(6, run.normal_force)
        .bind(7, run.shear_velocity)
        .bind(8, run.n_particles)
        .bind(9, run.seed)
        .bind(10, run.config.at("box").at("lx").get<double>())
        .bind(11, run.config.at("box").at("ly").get<double>())
        .bind(12, run.config.at("box").at("lz").get<double>())
        .bind(13, run.config.dump());
    upsert.run();
    select.bind(1, experiment_id).bind(2, run.label);
    select.step();
    ids.push_back(select.column_int(0));
    select.reset();
  }
  transaction.commit();
  return ids;
}

void ResultsStore::record_plan(const dag::Plan& plan, const std::vector<std::int64_t>& run_ids,
                               const std::string& physics_version,
                               const std::string& workdir_relative_stages) {
  Transaction transaction(db_);
  Statement stage = db_.prepare(
      "INSERT OR IGNORE INTO stages (stage_key, kind, params_json, physics_version, threads, "
      "status, log_path) VALUES (?, ?, ?, ?, ?, 'pending', ?)");
  Statement input = db_.prepare(
      "INSERT OR IGNORE INTO stage_inputs (stage_key, position, input_key) VALUES (?, ?, ?)");
  Statement placement =
      db_.prepare("INSERT OR REPLACE INTO run_stages (run_id, role, stage_key) VALUES (?, ?, ?)");
  for (const auto& s : plan.stages()) {
    stage.bind(1, s.key)
        .bind(2, std::string(dag::kind_name(s.kind)))
        .bind(3, s.params.dump())
        .bind(4, physics_version)
        .bind(5, s.threads)
        .bind(6, workdir_relative_stages + "/" + s.key + "/stage.log");
    stage.run();
    for (std::size_t i = 0; i < s.inputs.size(); ++i) {
      input.bind(1, s.key).bind(2, static_cast<std::int64_t>(i)).bind(3, s.inputs[i]);
      input.run();
    }
    for (const auto& p : s.placements) {
      placement.bind(1, run_ids[p.run]).bind(2, p.role).bind(3, s.key);
      placement.run();
    }
  }
  transaction.commit();
}

ResultsStore::AnalysisReaders ResultsStore::analysis_readers(const std::string& key) {
  Statement s = db_.prepare(
      "SELECT count(*), coalesce(sum(s.status <> 'done'), 0) FROM stage_inputs i "
      "JOIN stages s ON s.stage_key = i.stage_key WHERE i.input_key = ? AND s.kind = 'analyze'");
  s.bind(1, key);
  s.step();
  return {s.column_int(0), s.column_int(1)};
}

void ResultsStore::mark_running(const std::string& key, std::int64_t pid, const std::string& host,
                                const std::string& now) {
  Statement s = db_.prepare(
      "UPDATE stages SET status = 'running', attempts = attempts + 1, pid = ?, host = ?, "
      "started_at = ?, finished_at = NULL, error_text = NULL WHERE stage_key = ?");
  s.bind(1, pid).bind(2, host).bind(3, now).bind(4, key);
  s.run();
}

void ResultsStore::mark_status(const std::string& key, StageStatus status,
                               const std::optional<std::string>& error_text) {
  Statement s =
      db_.prepare("UPDATE stages SET status = ?, error_text = ?, pid = NULL WHERE stage_key = ?");
  s.bind(1, status_name(status)).bind(2, error_text).bind(3, key);
  s.run();
}

void ResultsStore::set_progress(const std::string& key, double fraction) {
  Statement s = db_.prepare("UPDATE stages SET progress = ? WHERE stage_key = ?");
  s.bind(1, fraction).bind(2, key);
  s.run();
}

std::size_t ingest_table_rows(Database& db, const std::string& table, const std::string& stage_key,
                              const std::filesystem::path& tsv) {
  if (!kResultTables.count(table)) throw SqliteError("no results table named " + table);
  std::set<std::string> allowed;
  {
    Statement info = db.prepare("SELECT name FROM pragma_table_info(?)");
    info.bind(1, table);
    while (info.step()) allowed.insert(info.column_text(0));
  }
  std::ifstream in(tsv);
  std::string line;
  if (!in || !std::getline(in, line)) throw SqliteError("cannot read rows from " + tsv.string());
  const auto columns = split_tabs(line);
  std::string sql = "INSERT INTO " + table + " (stage_key";
  std::string values = "?1";
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (!allowed.count(columns[i]) || columns[i] == "stage_key") {
      throw SqliteError(tsv.string() + ": column " + columns[i] + " is not in table " + table);
    }
    sql += ", " + columns[i];
    values += ", ?" + std::to_string(i + 2);
  }
  Statement clear = db.prepare("DELETE FROM " + table + " WHERE stage_key = ?");
  clear.bind(1, stage_key);
  clear.run();
  Statement insert = db.prepare(sql + ") VALUES (" + values + ")");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    const auto fields = split_tabs(line);
    if (fields.size() != columns.size()) {
      throw SqliteError(tsv.string() + ": row " + std::to_string(rows + 2) + " has " +
                        std::to_string(fields.size()) + " fields, the header " +
                        std::to_string(columns.size()));
    }
    insert.bind(1, stage_key);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      bind_field(insert, static_cast<int>(i) + 2, fields[i]);
    }
    insert.run();
    ++rows;
  }
  return rows;
}

std::size_t ResultsStore::ingest(const std::filesystem::path& stage_dir,
                                 const stages::Manifest& manifest,
                                 const experiment::Experiment& experiment,
                                 std::optional<std::int64_t> seed) {
  Transaction transaction(db_);
  std::size_t rows = 0;
  for (const auto& [table, artifact] : manifest.tables) {
    rows += ingest_table_rows(db_, table, manifest.stage_key, stage_dir / artifact);
  }
  {
    Statement clear = db_.prepare("DELETE FROM artifacts WHERE stage_key = ?");
    clear.bind(1, manifest.stage_key);
    clear.run();
    Statement insert =
        db_.prepare("INSERT INTO artifacts (stage_key, path, sha256, bytes) VALUES (?, ?, ?, ?)");
    for (const auto& a : manifest.artifacts) {
      insert.bind(1, manifest.stage_key)
          .bind(2, a.path)
          .bind(3, a.sha256)
          .bind(4, static_cast<std::int64_t>(a.bytes));
      insert.run();
    }
  }
  const BuildInfo& build = build_info();
  Statement provenance = db_.prepare(
      "INSERT OR REPLACE INTO provenance (stage_key, gsx_version, git_commit, compiler, "
      "compiler_flags, eigen_version, boost_version, sqlite_version, nlohmann_json_version, "
      "spdlog_version, host, threads, command_line, experiment_json, experiment_hash, seed, "
      "started_at, finished_at, wall_seconds, cpu_seconds, peak_memory_bytes, exit_status, "
      "error_text) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, "
      "?17, ?18, ?19, ?20, ?21, ?22, ?23)");
  provenance.bind(1, manifest.stage_key)
      .bind(2, build.gsx_version)
      .bind(3, build.git_commit)
      .bind(4, build.compiler)
      .bind(5, build.compiler_flags)
      .bind(6, build.eigen_version)
      .bind(7, build.boost_version)
      .bind(8, build.sqlite_version)
      .bind(9, build.nlohmann_json_version)
      .bind(10, build.spdlog_version)
      .bind(11, manifest.worker.host)
      .bind(12, manifest.worker.threads)
      .bind(13, manifest.worker.command_line)
      .bind(14, experiment.canonical.dump())
      .bind(15, experiment.hash)
      .bind(16, seed)
      .bind(17, manifest.worker.started_at)
      .bind(18, manifest.worker.finished_at)
      .bind(19, manifest.worker.wall_seconds)
      .bind(20, manifest.worker.cpu_seconds)
      .bind(21, manifest.worker.peak_memory_bytes)
      .bind(22, 0)
      .bind_null(23);
  provenance.run();
  Statement done = db_.prepare(
      "UPDATE stages SET status = 'done', progress = 1.0, pid = NULL, finished_at = ?, "
      "wall_seconds = ?, error_text = NULL, host = ?, started_at = COALESCE(started_at, ?) "
      "WHERE stage_key = ?");
  done.bind(1, manifest.worker.finished_at)
      .bind(2, manifest.worker.wall_seconds)
      .bind(3, manifest.worker.host)
      .bind(4, manifest.worker.started_at)
      .bind(5, manifest.stage_key);
  done.run();
  transaction.commit();
  return rows;
}

std::unordered_map<std::string, StageRecord> ResultsStore::stage_records() {
  std::unordered_map<std::string, StageRecord> records;
  Statement s = db_.prepare(
      "SELECT stage_key, kind, status, attempts, progress, host, pid, started_at, finished_at, "
      "wall_seconds, error_text, log_path FROM stages");
  while (s.step()) {
    StageRecord r;
    r.key = s.column_text(0);
    r.kind = s.column_text(1);
    const auto status = parse_status(s.column_text(2));
    if (!status) throw SqliteError("stage " + r.key + " has an unknown status " + s.column_text(2));
    r.status = *status;
    r.attempts = static_cast<int>(s.column_int(3));
    if (!s.is_null(4)) r.progress = s.column_double(4);
    r.host = optional_text(s, 5);
    if (!s.is_null(6)) r.pid = s.column_int(6);
    r.started_at = optional_text(s, 7);
    r.finished_at = optional_text(s, 8);
    if (!s.is_null(9)) r.wall_seconds = s.column_double(9);
    r.error_text = optional_text(s, 10);
    r.log_path = optional_text(s, 11);
    records.emplace(r.key, std::move(r));
  }
  return records;
}

std::optional<PreviousStage> ResultsStore::previous_stage(const std::string& experiment_name,
                                                          const std::string& current_hash,
                                                          const std::string& run_label,
                                                          std::size_t run_index,
                                                          const std::string& role) {
  // The newest earlier version of the experiment; in it the run of the same label, else the run
  // at the same position (a swept value that changed changes the label).
  Statement s = db_.prepare(
      "WITH previous AS (SELECT experiment_id FROM experiments WHERE name = ?1 AND "
      "experiment_hash <> ?2 ORDER BY last_run_at DESC, experiment_id DESC LIMIT 1), "
      "candidates AS (SELECT r.run_id, r.run_label = ?3 AS same_label, "
      "row_number() OVER (ORDER BY r.run_id) - 1 AS position FROM runs r "
      "WHERE r.experiment_id = (SELECT experiment_id FROM previous)) "
      "SELECT s.stage_key, s.params_json, s.physics_version FROM candidates c "
      "JOIN run_stages rs ON rs.run_id = c.run_id AND rs.role = ?5 "
      "JOIN stages s ON s.stage_key = rs.stage_key "
      "WHERE c.same_label OR c.position = ?4 ORDER BY c.same_label DESC LIMIT 1");
  s.bind(1, experiment_name)
      .bind(2, current_hash)
      .bind(3, run_label)
      .bind(4, static_cast<std::int64_t>(run_index))
      .bind(5, role);
  if (!s.step()) return std::nullopt;
  PreviousStage previous{s.column_text(0), s.column_text(1), s.column_text(2), {}};
  Statement inputs =
      db_.prepare("SELECT input_key FROM stage_inputs WHERE stage_key = ? ORDER BY position");
  inputs.bind(1, previous.key);
  while (inputs.step()) previous.inputs.push_back(inputs.column_text(0));
  return previous;
}

}  // namespace gsx::store

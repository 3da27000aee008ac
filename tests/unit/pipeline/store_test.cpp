// The results store: migrations, recording a plan, ingesting a stage in one transaction.
#include <gtest/gtest.h>

#include <fstream>

#include "dag/plan.hpp"
#include "store/results_store.hpp"
#include "store/schema_migrations.hpp"
#include "test_experiments.hpp"
#include "util/embedded_text.hpp"
#include "util/sha256.hpp"

namespace gsx::store {
namespace {

namespace fs = std::filesystem;

class StoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gsx_store_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::int64_t count(Database& db, const std::string& sql) {
    auto s = db.prepare(sql);
    s.step();
    return s.column_int(0);
  }
  fs::path dir_;
};

TEST_F(StoreTest, MigratesToTheCompiledVersionInWalMode) {
  auto store = ResultsStore::open_for_writing(dir_ / "gsx.sqlite");
  EXPECT_EQ(store.database().user_version(), current_schema_version());
  auto mode = store.database().prepare("PRAGMA journal_mode");
  mode.step();
  EXPECT_EQ(mode.column_text(0), "wal");
  // Opening again applies nothing twice.
  auto again = ResultsStore::open_for_writing(dir_ / "gsx.sqlite");
  EXPECT_EQ(again.database().user_version(), current_schema_version());
}

TEST_F(StoreTest, RefusesADatabaseFromANewerGsx) {
  {
    auto store = ResultsStore::open_for_writing(dir_ / "gsx.sqlite");
    store.database().execute("PRAGMA user_version = 99");
  }
  EXPECT_THROW(ResultsStore::open_for_writing(dir_ / "gsx.sqlite"), SqliteError);
}

// Schema 6 rebuilds the stages table to admit imported runs' stages: a database of schema 5 with
// a run in it keeps every row, every reference to its stages holds, and an import stage goes in.
TEST_F(StoreTest, MigratingAFilledDatabaseToImportedRunsKeepsItsStages) {
  {
    Database db(dir_ / "gsx.sqlite", Database::Mode::read_write_create);
    db.execute("PRAGMA foreign_keys = ON");
    const auto migrations = embedded::schema_migrations();
    for (std::size_t v = 0; v < 5; ++v) db.execute(migrations[v].text);
    db.execute("PRAGMA user_version = 5");
    db.execute(
        "INSERT INTO experiments (name, experiment_hash, canonical_json, source, first_run_at, "
        "last_run_at) VALUES ('e', 'h', '{}', 's', 't', 't');"
        "INSERT INTO runs (experiment_id, run_label, protocol, confining_stress, shear_velocity, "
        "n_particles, seed, lx, ly, lz, config_json) VALUES (1, 'r', 'constant_pressure', 1, 1, "
        "1, 1, 1, 1, 1, '{}');"
        "INSERT INTO stages (stage_key, kind, params_json, physics_version, threads, status) "
        "VALUES ('a', 'pack', '{}', 'v', 1, 'done'), ('b', 'consolidate', '{}', 'v', 1, 'done');"
        "INSERT INTO stage_inputs VALUES ('b', 0, 'a');"
        "INSERT INTO run_stages VALUES (1, 'pack', 'a'), (1, 'consolidate', 'b');");
  }
  auto store = ResultsStore::open_for_writing(dir_ / "gsx.sqlite");
  Database& db = store.database();
  EXPECT_EQ(db.user_version(), current_schema_version());
  EXPECT_EQ(count(db, "SELECT count(*) FROM stages WHERE status = 'done'"), 2);
  EXPECT_EQ(count(db, "SELECT count(*) FROM stage_inputs"), 1);
  EXPECT_EQ(count(db, "SELECT count(*) FROM pragma_foreign_key_check"), 0);
  db.execute(
      "INSERT INTO stages (stage_key, kind, params_json, physics_version, threads, status) "
      "VALUES ('c', 'import', '{}', 'v', 1, 'pending')");
  EXPECT_THROW(db.execute("INSERT INTO stages (stage_key, kind, params_json, physics_version, "
                          "threads, status) VALUES ('d', 'other', '{}', 'v', 1, 'pending')"),
               SqliteError);
  // Its references are still enforced.
  EXPECT_THROW(db.execute("INSERT INTO stage_inputs VALUES ('c', 0, 'missing')"), SqliteError);
}

// A run killed while the database was open leaves its last commits in gsx.sqlite-wal. A read of
// the unchanging file (immutable, as status and query read) would not see them: it reads through
// the write-ahead log instead.
TEST_F(StoreTest, AReadSeesCommitsLeftInTheWriteAheadLogOfAKilledRun) {
  auto writer = ResultsStore::open_for_writing(dir_ / "gsx.sqlite");
  writer.database().execute("PRAGMA wal_autocheckpoint = 0");
  writer.database().execute(
      "INSERT INTO experiments (name, experiment_hash, canonical_json, source, first_run_at, "
      "last_run_at) VALUES ('e', 'h', '{}', 's', 't', 't')");
  // The files as a SIGKILL leaves them: the database and its log, the writer gone.
  const fs::path killed = dir_ / "killed";
  fs::create_directories(killed);
  fs::copy_file(dir_ / "gsx.sqlite", killed / "gsx.sqlite");
  fs::copy_file(dir_ / "gsx.sqlite-wal", killed / "gsx.sqlite-wal");
  ASSERT_GT(fs::file_size(killed / "gsx.sqlite-wal"), 0u);
  auto reader = ResultsStore::open_read_only(killed / "gsx.sqlite", /*unchanging=*/true);
  EXPECT_EQ(count(reader.database(), "SELECT count(*) FROM experiments"), 1);
}

TEST_F(StoreTest, RecordsRunsWithTheirFilterColumnsAndSharedStages) {
  nlohmann::json d = testing::small_experiment();
  d["sweep"] = {{"loading.confining_stress", {"1 MPa", "10 MPa"}}};
  const auto e = experiment::parse_experiment(d.dump(), "t.json");
  const auto plan = dag::build_plan(e, "v1");
  auto store = ResultsStore::open_for_writing(dir_ / "gsx.sqlite");
  const auto id = store.record_experiment(e, "2026-01-01T00:00:00.000Z");
  const auto runs = store.record_runs(id, e);
  store.record_plan(plan, runs, "v1", "stages");
  store.record_plan(plan, runs, "v1", "stages");  // idempotent
  auto& db = store.database();
  EXPECT_EQ(count(db,
                  "SELECT count(*) FROM runs WHERE confining_stress = 1e7 AND "
                  "protocol = 'constant_pressure' AND n_particles = 300"),
            1);
  EXPECT_EQ(count(db, "SELECT count(*) FROM stages"), static_cast<std::int64_t>(plan.size()));
  EXPECT_EQ(count(db, "SELECT count(DISTINCT stage_key) FROM run_stages WHERE role = 'pack'"), 1);
  EXPECT_EQ(count(db, "SELECT count(*) FROM stages WHERE status = 'pending'"),
            static_cast<std::int64_t>(plan.size()));
}

TEST_F(StoreTest, IngestReplacesAStagesRowsInOneTransaction) {
  const auto e = experiment::parse_experiment(testing::small_experiment().dump(), "t.json");
  const auto plan = dag::build_plan(e, "v1");
  auto store = ResultsStore::open_for_writing(dir_ / "gsx.sqlite");
  store.record_plan(plan, store.record_runs(store.record_experiment(e, "t0"), e), "v1", "stages");
  const auto& shear = *std::find_if(plan.stages().begin(), plan.stages().end(),
                                    [](const auto& s) { return s.kind == dag::StageKind::shear; });
  const std::string rows =
      "step\ttime\tshear_displacement\tmu\tnormal_stress\tshear_stress\tthickness\tporosity\t"
      "z_mean\tkinetic_energy\tinertial_number\n"
      "1\t1e-06\t6e-09\t0.41\t500000\t205000\t0.0005\t0.4\t4.5\t1e-12\t1e-05\n"
      "2\t2e-06\t1.2e-08\t0.1234567890123456789\t500000\t205000\t0.0005\t0.4\t4.5\t1e-12\t1e-05\n";
  { std::ofstream(dir_ / "ts.tsv") << rows; }
  stages::Manifest m;
  m.stage_key = shear.key;
  m.kind = "shear";
  m.artifacts = {{"ts.tsv", util::sha256_hex(rows), rows.size()}};
  m.tables = {{"time_series", "ts.tsv"}};
  m.worker = {"host", 1, "gsx worker", "t0", "t1", 1.0, 0.5, 1024};
  EXPECT_EQ(store.ingest(dir_, m, e, 1), 2u);
  EXPECT_EQ(store.ingest(dir_, m, e, 1), 2u);  // again: replaced, not duplicated
  auto& db = store.database();
  EXPECT_EQ(count(db, "SELECT count(*) FROM time_series"), 2);
  EXPECT_EQ(count(db, "SELECT count(*) FROM run_time_series"), 2);
  auto mu = db.prepare("SELECT mu FROM time_series WHERE step = 2");
  mu.step();
  EXPECT_EQ(mu.column_double(0), 0.1234567890123456789);
  EXPECT_EQ(count(db,
                  "SELECT count(*) FROM provenance WHERE git_commit <> '' AND "
                  "sqlite_version <> '' AND eigen_version <> ''"),
            1);
  EXPECT_EQ(count(db, "SELECT count(*) FROM stages WHERE status = 'done'"), 1);

  // A malformed row makes the whole stage roll back: nothing of it lands.
  { std::ofstream(dir_ / "ts.tsv") << rows << "3\t1\n"; }
  EXPECT_THROW(store.ingest(dir_, m, e, 1), SqliteError);
  EXPECT_EQ(count(db, "SELECT count(*) FROM time_series"), 2);
}

TEST_F(StoreTest, RejectsUnknownColumns) {
  auto store = ResultsStore::open_for_writing(dir_ / "gsx.sqlite");
  { std::ofstream(dir_ / "bad.tsv") << "step\tbogus\n1\t2\n"; }
  EXPECT_THROW(ingest_table_rows(store.database(), "time_series", "k", dir_ / "bad.tsv"),
               SqliteError);
  EXPECT_THROW(ingest_table_rows(store.database(), "runs", "k", dir_ / "bad.tsv"), SqliteError);
}

}  // namespace
}  // namespace gsx::store

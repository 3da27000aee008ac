// End-to-end runs of the executor and the store with the synthetic stage kinds: run, resume,
// failures and retries, locks, damaged artifacts, SIGTERM, and SIGKILL at several points.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "gsx_process.hpp"
#include "stages/manifest.hpp"
#include "util/sha256.hpp"

namespace gsx::testing {
namespace {

namespace fs = std::filesystem;

const std::string kGsx = GSX_SYNTHETIC_BINARY;

class Executor : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("gsx_it_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    experiment_ = write_experiment("sweep.json", {"1 MPa", "2 MPa", "3 MPa"});
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path write_experiment(const std::string& name, const std::vector<std::string>& stresses) {
    std::string list;
    for (const auto& s : stresses) list += (list.empty() ? "\"" : ", \"") + s + "\"";
    const fs::path path = root_ / name;
    std::ofstream(path) << R"({
      "name": "it",
      "base": {
        "particles": {"count": 300},
        "box": {"lx": "2 mm", "ly": "0.5 mm", "lz": "0.8 mm"},
        "shear": {"velocity": "6 mm/s", "displacement": "0.03 mm", "segment_displacement": "0.01 mm"},
        "outputs": {"sample_interval": "1 us", "snapshot_interval": "0.5 ms"}
      },
      "sweep": {"loading.confining_stress": [)" +
                               list + R"(]}
    })";
    return path;
  }
  ProcessResult gsx(std::vector<std::string> args,
                    const std::map<std::string, std::string>& env = {}) {
    args.insert(args.begin(), kGsx);
    return run_process(args, env);
  }
  ProcessResult run(const fs::path& workdir, std::vector<std::string> extra = {},
                    const std::map<std::string, std::string>& env = {}) {
    std::vector<std::string> args{
        "run", experiment_.string(), "--workdir", workdir.string(), "--jobs",
        "2",   "--progress",         "log"};
    args.insert(args.end(), extra.begin(), extra.end());
    return gsx(args, env);
  }
  // A shear stage's published time_series.tsv (the last one found), for damaging it.
  static fs::path published_time_series(const fs::path& workdir) {
    fs::path found;
    for (const auto& entry : fs::recursive_directory_iterator(workdir / "stages")) {
      if (entry.path().filename() == "time_series.tsv") found = entry.path();
    }
    return found;
  }
  fs::path root_;
  fs::path experiment_;
};

TEST_F(Executor, RunsAllStagesOnceAndResumeRunsNothing) {
  const fs::path w = root_ / "w";
  const auto first = run(w);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const fs::path db = w / "gsx.sqlite";
  // 1 pack + 3 x (consolidate + 3 shear + 3 analyze + events) + 1 report
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM stages WHERE status = 'done'"), 26);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM time_series"), 3 * 3 * 50);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM run_time_series WHERE confining_stress = 2e6"),
            150);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM provenance"), 26);
  EXPECT_TRUE(fs::exists(w / "figures" / "summary.svg"));
  for (const auto& entry : fs::recursive_directory_iterator(w)) {  // no lock or temporary left
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name != "gsx.lock" && name != ".worker.lock" && !name.starts_with(".tmp."))
        << entry.path();
  }
  const std::string results = dump_results(db);
  const auto again = run(w);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output.find("done: "), std::string::npos) << again.output;  // nothing re-ran
  EXPECT_EQ(dump_results(db), results);
  const auto status = gsx({"status", "--workdir", w.string()});
  EXPECT_EQ(status.exit_code, 0);
  EXPECT_NE(status.output.find("loading.confining_stress=2e+06     10/10     done"),
            std::string::npos)
      << status.output;
}

TEST_F(Executor, DryRunSaysWhatWouldRunAndWhyAndWritesNothing) {
  const fs::path w = root_ / "w";
  const auto fresh = gsx({"run", experiment_.string(), "--workdir", w.string(), "--dry-run"});
  ASSERT_EQ(fresh.exit_code, 0) << fresh.output;
  EXPECT_NE(fresh.output.find("run    "), std::string::npos);
  EXPECT_NE(fresh.output.find(": new"), std::string::npos);
  EXPECT_FALSE(fs::exists(w));
  ASSERT_EQ(run(w).exit_code, 0);
  experiment_ = write_experiment("changed.json", {"1 MPa", "2 MPa", "4 MPa"});
  const auto changed = gsx({"run", experiment_.string(), "--workdir", w.string(), "--dry-run"});
  ASSERT_EQ(changed.exit_code, 0) << changed.output;
  EXPECT_NE(changed.output.find("invalidated by loading.confining_stress: 3000000.0 -> 4000000.0"),
            std::string::npos)
      << changed.output;
  EXPECT_NE(changed.output.find("done   "), std::string::npos);
  EXPECT_NE(changed.output.find("9 of 26 stage(s) would run"), std::string::npos) << changed.output;
}

TEST_F(Executor, FailedStageIsReportedItsDependantsSkippedOthersFinish) {
  const fs::path w = root_ / "w";
  const auto result = run(w, {}, {{"GSX_SYNTHETIC_FAIL", "consolidate"}});
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("synthetic failure of consolidate"), std::string::npos)
      << result.output;
  const fs::path db = w / "gsx.sqlite";
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM stages WHERE status = 'failed'"), 1);
  // Its 3 shear, 3 analyze, events and the report are skipped; the other two runs finish.
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM stages WHERE status = 'skipped'"), 8);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM stages WHERE status = 'done'"), 1 + 2 * 8);
  // Without the failure, the same command finishes what is left.
  ASSERT_EQ(run(w).exit_code, 0);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM stages WHERE status = 'done'"), 26);
}

TEST_F(Executor, RetriesAFailedStage) {
  const fs::path w = root_ / "w";
  const auto result = run(w, {"--retries", "1"}, {{"GSX_SYNTHETIC_FAIL_ONCE", "report"}});
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("retrying (1 of 1)"), std::string::npos) << result.output;
  EXPECT_EQ(count_rows(w / "gsx.sqlite", "SELECT attempts FROM stages WHERE kind = 'report'"), 2);
}

TEST_F(Executor, DamagedArtifactIsRecomputedToTheSameBytes) {
  const fs::path w = root_ / "w";
  ASSERT_EQ(run(w).exit_code, 0);
  const std::string results = dump_results(w / "gsx.sqlite");
  const fs::path victim = published_time_series(w);
  ASSERT_FALSE(victim.empty());
  std::ofstream(victim, std::ios::app) << "garbage\n";
  const auto again = run(w);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("does not match its SHA-256; recomputing"), std::string::npos);
  EXPECT_NE(again.output.find("1 recomputed"), std::string::npos);
  EXPECT_EQ(dump_results(w / "gsx.sqlite"), results);

  // The worker stamped what it wrote (stages/artifact_check.hpp): a same-size change in place
  // with its mtime put back is still caught, by the ctime.
  const fs::path rewritten = published_time_series(w);
  const auto written = fs::last_write_time(rewritten);
  const auto bytes = fs::file_size(rewritten);
  std::ofstream(rewritten, std::ios::binary | std::ios::trunc) << std::string(bytes, 'x');
  fs::last_write_time(rewritten, written);
  const auto third = run(w);
  ASSERT_EQ(third.exit_code, 0) << third.output;
  EXPECT_NE(third.output.find("does not match its SHA-256; recomputing"), std::string::npos);
  EXPECT_EQ(dump_results(w / "gsx.sqlite"), results);
}

TEST_F(Executor, ADamagedDatabaseIsSetAsideAndRebuiltFromTheStages) {
  const fs::path w = root_ / "w";
  ASSERT_EQ(run(w).exit_code, 0);
  const fs::path db = w / "gsx.sqlite";
  const std::string results = dump_results(db);
  {  // one 4 KiB page in the middle of the file overwritten, as a bad sector or a stray write
    std::fstream file(db, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(static_cast<std::streamoff>(fs::file_size(db) / 2 / 4096 * 4096));
    const std::string garbage(4096, '\x55');
    file.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  const auto again = run(w);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("is damaged (quick_check:"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("rebuilt from the stage directories"), std::string::npos);
  int kept = 0;
  for (const auto& entry : fs::directory_iterator(w)) {
    kept += entry.path().filename().string().starts_with("gsx.sqlite.damaged-") ? 1 : 0;
  }
  EXPECT_EQ(kept, 1);
  EXPECT_EQ(dump_results(db), results);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM stages WHERE status = 'done'"), 26);
  const auto quiet = run(w);
  EXPECT_EQ(quiet.output.find("is damaged"), std::string::npos) << quiet.output;
}

// A stage whose published output is bad under a manifest that vouches for it (a worker bug, a
// hand edit with the checksum updated): ingesting it fails that stage alone, with how to recover,
// and --rerun recomputes it and what depends on it.
TEST_F(Executor, AStageWhoseOutputCannotBeIngestedFailsAloneAndRerunRecomputesIt) {
  const fs::path w = root_ / "w";
  ASSERT_EQ(run(w).exit_code, 0);
  const std::string results = dump_results(w / "gsx.sqlite");
  const fs::path victim = published_time_series(w);
  ASSERT_FALSE(victim.empty());
  const fs::path stage_dir = victim.parent_path();
  std::ofstream(victim, std::ios::app) << "1\t2\t3\n";  // a row with too few fields
  stages::Manifest manifest = *stages::read_manifest(stage_dir);
  for (auto& artifact : manifest.artifacts) {
    if (artifact.path != "time_series.tsv") continue;
    artifact.sha256 = util::sha256_file(victim);
    artifact.bytes = fs::file_size(victim);
  }
  stages::write_manifest(stage_dir, manifest);
  fs::remove(w / "gsx.sqlite");  // so that every stage is ingested again
  const auto broken = run(w);
  EXPECT_EQ(broken.exit_code, 1) << broken.output;
  const std::string key = stage_dir.filename().string().substr(0, 12);
  EXPECT_NE(broken.output.find("cannot be ingested"), std::string::npos) << broken.output;
  EXPECT_NE(broken.output.find("gsx run --rerun " + key), std::string::npos) << broken.output;
  EXPECT_EQ(count_rows(w / "gsx.sqlite", "SELECT count(*) FROM stages WHERE status = 'failed'"), 1);
  EXPECT_GT(count_rows(w / "gsx.sqlite", "SELECT count(*) FROM stages WHERE status = 'done'"), 15);
  const auto status = gsx({"status", "--workdir", w.string()});
  EXPECT_NE(status.output.find("--rerun " + key), std::string::npos) << status.output;
  const auto unknown = run(w, {"--rerun", "ffffffffff"});
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  // The dry run says what the run will do: the stage and its dependants, from their start.
  const auto dry = run(w, {"--rerun", key, "--dry-run"});
  ASSERT_EQ(dry.exit_code, 0) << dry.output;
  EXPECT_NE(dry.output.find(key + "  shear       shear/"), std::string::npos) << dry.output;
  EXPECT_NE(dry.output.find("--rerun: recomputed from its start"), std::string::npos);
  const auto rerun = run(w, {"--rerun", key});
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_NE(rerun.output.find("rerun: "), std::string::npos) << rerun.output;
  EXPECT_EQ(dump_results(w / "gsx.sqlite"), results);
}

// SLURM asked for where it is not installed: the machine's failure (exit 5), nothing submitted.
TEST_F(Executor, TheSlurmExecutorWithoutSlurmIsAnEnvironmentFailure) {
  const fs::path w = root_ / "w";
  const auto result = run(w, {"--executor", "slurm"}, {{"PATH", "/nonexistent"}});
  EXPECT_EQ(result.exit_code, 5) << result.output;
  EXPECT_NE(result.output.find("is SLURM installed on this machine?"), std::string::npos)
      << result.output;
}

TEST_F(Executor, SecondRunOnALockedWorkdirRefuses) {
  const fs::path w = root_ / "w";
  const pid_t first = start_process({kGsx, "run", experiment_.string(), "--workdir", w.string(),
                                     "--jobs", "1", "--progress", "log"},
                                    root_ / "first.out", {{"GSX_SYNTHETIC_CHUNK_MS", "100"}});
  while (!fs::exists(w / "gsx.sqlite")) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto second = run(w);
  EXPECT_EQ(second.exit_code, 4) << second.output;
  EXPECT_NE(second.output.find("is in use by gsx process " + std::to_string(first)),
            std::string::npos)
      << second.output;
  ::kill(first, SIGKILL);
  wait_process(first);
  // The dead owner's lock is taken over.
  const auto third = run(w);
  EXPECT_EQ(third.exit_code, 0) << third.output;
}

TEST_F(Executor, SigtermCheckpointsAndTheRerunGivesTheSameResults) {
  const fs::path reference = root_ / "reference";
  ASSERT_EQ(run(reference).exit_code, 0);
  const fs::path w = root_ / "w";
  const pid_t pid = start_process({kGsx, "run", experiment_.string(), "--workdir", w.string(),
                                   "--jobs", "2", "--progress", "log"},
                                  root_ / "term.out", {{"GSX_SYNTHETIC_CHUNK_MS", "60"}});
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  ::kill(pid, SIGTERM);
  EXPECT_EQ(wait_process(pid), 130);
  EXPECT_GT(count_rows(w / "gsx.sqlite", "SELECT count(*) FROM stages WHERE status = 'pending'"),
            0);
  ASSERT_EQ(run(w).exit_code, 0);
  EXPECT_EQ(dump_results(w / "gsx.sqlite"), dump_results(reference / "gsx.sqlite"));
}

TEST_F(Executor, KillNineAtSeveralPointsThenResumeEqualsAnUninterruptedRun) {
  const fs::path reference = root_ / "reference";
  ASSERT_EQ(run(reference).exit_code, 0);
  const std::string expected = dump_results(reference / "gsx.sqlite");
  const fs::path w = root_ / "w";
  for (int delay_ms : {150, 400, 250, 600, 350}) {
    const pid_t pid = start_process({kGsx, "run", experiment_.string(), "--workdir", w.string(),
                                     "--jobs", "2", "--progress", "log"},
                                    root_ / "kill.out");
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(pid, SIGKILL);
    wait_process(pid);
  }
  const auto last = run(w);
  ASSERT_EQ(last.exit_code, 0) << last.output;
  EXPECT_EQ(dump_results(w / "gsx.sqlite"), expected);
  EXPECT_EQ(count_rows(w / "gsx.sqlite", "SELECT count(*) FROM time_series"), 450);
}

TEST_F(Executor, AWorkerRefusesAStagePlannedByABuildWithAnotherFloatingPointFingerprint) {
  const fs::path w = root_ / "w";
  ASSERT_EQ(run(w).exit_code, 0);
  fs::path stage;
  for (const auto& entry : fs::directory_iterator(w / "stages")) {
    std::ifstream in(entry.path() / "stage.json");
    const std::string spec((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (spec.find("\"kind\": \"pack\"") != std::string::npos) stage = entry.path();
  }
  ASSERT_FALSE(stage.empty());
  std::ifstream in(stage / "stage.json");
  std::string spec((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const auto at = spec.find("+fp-");
  ASSERT_NE(at, std::string::npos) << spec;
  spec.insert(at + 4, "x86-64-sse2-elsewhere-");
  std::ofstream(stage / "stage.json") << spec;
  fs::remove(stage / "manifest.json");
  const auto worker = gsx({"worker", "--stage", stage.string()});
  EXPECT_EQ(worker.exit_code, 1) << worker.output;
  EXPECT_NE(worker.output.find("would not give the same bits"), std::string::npos) << worker.output;
  EXPECT_FALSE(fs::exists(stage / "manifest.json"));
}

TEST_F(Executor, InvalidExperimentWritesNothing) {
  const fs::path bad = root_ / "bad.json";
  std::ofstream(bad) << R"({"name": "x", "base": {"particles": {}}})";
  const fs::path w = root_ / "w";
  const auto result = gsx({"run", bad.string(), "--workdir", w.string()});
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_NE(result.output.find("/base/particles: missing required key \"count\""),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(w));
}

TEST_F(Executor, QueryIsReadOnlyAndFormats) {
  const fs::path w = root_ / "w";
  ASSERT_EQ(run(w).exit_code, 0);
  const auto csv = gsx({"query", "--workdir", w.string(), "--format", "csv",
                        "SELECT run_label, confining_stress / 1e6 AS mpa FROM runs ORDER BY run_id "
                        "LIMIT 1"});
  EXPECT_EQ(csv.output, "run_label,mpa\nloading.confining_stress=1e+06,1\n");
  const auto json =
      gsx({"query", "--workdir", w.string(), "--format", "json", "SELECT count(*) AS n FROM runs"});
  EXPECT_NE(json.output.find("\"n\": 3"), std::string::npos) << json.output;
  const auto write = gsx({"query", "--workdir", w.string(), "DELETE FROM runs"});
  EXPECT_EQ(write.exit_code, 3);
  EXPECT_NE(write.output.find("this one would write"), std::string::npos) << write.output;
  // A refused statement creates nothing: it is never run.
  const fs::path copy = root_ / "copy.sqlite";
  const auto vacuum =
      gsx({"query", "--workdir", w.string(), "VACUUM INTO '" + copy.string() + "'"});
  EXPECT_EQ(vacuum.exit_code, 3) << vacuum.output;
  EXPECT_FALSE(fs::exists(copy));
  const auto two = gsx({"query", "--workdir", w.string(), "SELECT 1; SELECT 2"});
  EXPECT_EQ(two.exit_code, 3) << two.output;
  EXPECT_NE(two.output.find("one statement at a time"), std::string::npos) << two.output;
  EXPECT_EQ(gsx({"query", "--workdir", w.string(), "SELECT 1; -- a comment"}).exit_code, 0);
  // Reading leaves nothing beside the database (no -wal, no -shm), so read-only media work.
  ASSERT_EQ(gsx({"status", "--workdir", w.string()}).exit_code, 0);
  EXPECT_FALSE(fs::exists(w / "gsx.sqlite-wal"));
  EXPECT_FALSE(fs::exists(w / "gsx.sqlite-shm"));
  EXPECT_EQ(count_rows(w / "gsx.sqlite", "SELECT count(*) FROM runs"), 3);  // nothing deleted
}

}  // namespace
}  // namespace gsx::testing

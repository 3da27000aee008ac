// The real gsx on a tiny layer: every stage kind drives the engine (pack, consolidate, shear in
// two segments, analyze, events, report), and a run killed with SIGKILL at several points then
// resumed gives bit-identical results, rows and artifacts, to an uninterrupted one.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <thread>

#include "gsx_process.hpp"

namespace gsx::testing {
namespace {

namespace fs = std::filesystem;

const std::string kGsx = GSX_BINARY;

class EngineRun : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("gsx_engine_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    experiment_ = root_ / "tiny.json";
    std::ofstream(experiment_) << R"({
      "name": "tiny",
      "base": {
        "particles": {"count": 100},
        "box": {"lx": "1 mm", "ly": "0.5 mm", "lz": "0.8 mm"},
        "loading": {"confining_stress": "500 kPa"},
        "consolidation": {"max_duration": "1 ms"},
        "shear": {"velocity": "6 mm/s", "displacement": "0.006 mm", "segment_displacement": "0.003 mm"},
        "outputs": {"sample_interval": "5 us", "snapshot_interval": "0.1 ms"}
      }
    })";
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  ProcessResult run(const fs::path& workdir) {
    return run_process({kGsx, "run", experiment_.string(), "--workdir", workdir.string(), "--jobs",
                        "2", "--progress", "log"});
  }
  // Starts `gsx run <experiment> --workdir <workdir>` again and again, each killed with SIGKILL
  // after the next of `delays_ms`.
  void kill_runs(const fs::path& experiment, const fs::path& workdir,
                 std::initializer_list<int> delays_ms) {
    for (int delay_ms : delays_ms) {
      const pid_t pid = start_process({kGsx, "run", experiment.string(), "--workdir",
                                       workdir.string(), "--jobs", "2", "--progress", "log"},
                                      root_ / "kill.out");
      std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
      ::kill(pid, SIGKILL);
      wait_process(pid);
    }
  }
  // The tiny experiment with `changes` merged in (RFC 7386), as <root>/<name>.json.
  fs::path variant(const std::string& name, const nlohmann::json& changes) {
    std::ifstream in(experiment_);
    nlohmann::json document = nlohmann::json::parse(in);
    document.merge_patch(changes);
    const fs::path path = root_ / (name + ".json");
    std::ofstream(path) << document.dump(2);
    return path;
  }
  fs::path root_;
  fs::path experiment_;
};

TEST_F(EngineRun, RunsEveryStageKindIntoTheStore) {
  const fs::path w = root_ / "w";
  const auto result = run(w);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const fs::path db = w / "gsx.sqlite";
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM stages WHERE status = 'done'"), 8);
  EXPECT_GT(count_rows(db, "SELECT count(*) FROM run_time_series"), 100);
  EXPECT_GT(count_rows(db, "SELECT count(*) FROM run_network"), 5);
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM run_network WHERE b_mean < 0 OR b_mean > 1 OR "
                       "nodes <> 100"),
            0);
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM run_time_series WHERE NOT (thickness > 0 AND "
                       "porosity > 0 AND porosity < 1)"),
            0);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM particle_snapshots"),
            count_rows(db, "SELECT count(*) FROM network_measures"));
  EXPECT_TRUE(fs::exists(w / "figures" / "quicklook_base.svg"));
  EXPECT_TRUE(fs::exists(w / "figures" / "quicklook_base.png"));

  // The paper's figures of a real run, from its database, on one page.
  const auto report = run_process({kGsx, "report", "-w", w.string()});
  EXPECT_EQ(report.exit_code, 0) << report.output;
  for (const char* file :
       {"fig2ab_base.png", "fig2ab_base.svg", "fig4_base.png", "fig5_base.png", "index.html"}) {
    EXPECT_TRUE(fs::exists(w / "figures" / file)) << file << "\n" << report.output;
  }
  const auto again = run_process({kGsx, "report", "-w", w.string()});
  EXPECT_NE(again.output.find("unchanged: fig2ab_base"), std::string::npos) << again.output;

  // Every query shipped for the paper's figures runs on a real workdir, for every experiment and
  // run (parameters unbound) and filtered to one.
  int queries = 0;
  for (const auto& entry : fs::directory_iterator(GSX_QUERIES_DIR)) {
    if (entry.path().extension() != ".sql") continue;
    ++queries;
    const auto all =
        run_process({kGsx, "query", "-w", w.string(), "--file", entry.path().string()});
    EXPECT_EQ(all.exit_code, 0) << entry.path() << "\n" << all.output;
  }
  EXPECT_GE(queries, 10);
  const std::string fig2a = std::string(GSX_QUERIES_DIR) + "/fig2a_friction_and_b.sql";
  const auto mine = run_process({kGsx, "query", "-w", w.string(), "--format", "csv", "--file",
                                 fig2a, "--param", "experiment=tiny", "--param", "run=base"});
  ASSERT_EQ(mine.exit_code, 0) << mine.output;
  EXPECT_NE(mine.output.find("tiny,base,b_mean,"), std::string::npos) << mine.output;
  const auto other = run_process({kGsx, "query", "-w", w.string(), "--format", "csv", "--file",
                                  fig2a, "--param", "run=no such run"});
  EXPECT_EQ(other.output, "experiment,run_label,signal,time,value\n");
  const auto unknown =
      run_process({kGsx, "query", "-w", w.string(), "--file", fig2a, "--param", "stress=1e6"});
  EXPECT_EQ(unknown.exit_code, 3);
  EXPECT_NE(unknown.output.find("--param stress=1e6: the query has no parameter :stress (it has "
                                ":experiment, :run)"),
            std::string::npos)
      << unknown.output;
}

TEST_F(EngineRun, KillNineAtSeveralPointsThenResumeIsBitIdentical) {
  const fs::path reference = root_ / "reference";
  ASSERT_EQ(run(reference).exit_code, 0);
  const std::string expected = dump_results(reference / "gsx.sqlite");
  const fs::path w = root_ / "w";
  kill_runs(experiment_, w, {700, 1500, 2500, 3500});
  const auto last = run(w);
  ASSERT_EQ(last.exit_code, 0) << last.output;
  EXPECT_EQ(dump_results(w / "gsx.sqlite"), expected);
}

// A velocity-step series continued from the tiny layer's state after its first segment
// (experiment/continuation.hpp): in the source's workdir it runs none of the source's stages
// again; its runs hold only their own shear, at their own velocities; the report draws the
// statistics against the drive when it can; and killed at several points then resumed, it ends with
// the rows of an uninterrupted run.
TEST_F(EngineRun, AContinuedRunSharesItsSourcesStagesAndResumesBitIdentically) {
  const fs::path steps = variant("steps", nlohmann::json::parse(R"({
    "name": "steps",
    "base": {"continuation": {"from_displacement": "0.003 mm", "shear": {"displacement": "0.003 mm"}}},
    "series": [{"label": "v3", "set": {"continuation.shear.velocity": "3 mm/s"}},
               {"label": "v1.5", "set": {"continuation.shear.velocity": "1.5 mm/s"}}]
  })"));
  const auto run_steps = [&](const fs::path& workdir) {
    return run_process({kGsx, "run", steps.string(), "--workdir", workdir.string(), "--jobs", "2",
                        "--progress", "log"});
  };
  const fs::path w = root_ / "w";
  ASSERT_EQ(run(w).exit_code, 0);
  const auto continued = run_steps(w);
  ASSERT_EQ(continued.exit_code, 0) << continued.output;
  const fs::path db = w / "gsx.sqlite";
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM stages WHERE attempts <> 1"), 0);
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM run_stages a JOIN run_stages b USING (stage_key) "
                       "WHERE a.role = 'source/shear/0' AND b.role = 'shear/0'"),
            2);
  EXPECT_EQ(count_rows(db,
                       "SELECT count(*) FROM run_time_series WHERE experiment = 'steps' AND "
                       "shear_displacement < 0.003e-3"),
            0);
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM runs WHERE shear_velocity IN (3e-3, 1.5e-3)"), 2);
  const auto report = run_process({kGsx, "report", "-w", w.string(), "--experiment", "steps"});
  EXPECT_EQ(report.exit_code, 0) << report.output;
  // The tiny layer has no major slip: the figure against the drive says so (report_test draws it).
  EXPECT_NE(report.output.find("not drawn: drive_steps: no run has a major slip scored"),
            std::string::npos)
      << report.output;

  const fs::path reference = root_ / "reference";
  ASSERT_EQ(run_steps(reference).exit_code, 0);
  const fs::path killed = root_ / "killed";
  kill_runs(steps, killed, {700, 1500, 2500});
  const auto last = run_steps(killed);
  ASSERT_EQ(last.exit_code, 0) << last.output;
  EXPECT_EQ(dump_results(killed / "gsx.sqlite"), dump_results(reference / "gsx.sqlite"));
}

// execution.prune_snapshots: the snapshots of every analysed segment are deleted (their hashes
// stay in the manifest), a second gsx run finds every stage done, and an analysis asked for
// again recomputes its segment first, to the rows of a run that kept its snapshots.
TEST_F(EngineRun, PrunedSnapshotsAreRecomputedWhenAnAnalysisNeedsThem) {
  const fs::path reference = root_ / "reference";
  ASSERT_EQ(run(reference).exit_code, 0);
  const fs::path pruning = variant("pruning", {{"execution", {{"prune_snapshots", true}}}});
  const auto run_pruning = [&](const fs::path& workdir, std::vector<std::string> more = {}) {
    std::vector<std::string> argv{
        kGsx, "run", pruning.string(), "--workdir", workdir.string(), "--progress", "log"};
    argv.insert(argv.end(), more.begin(), more.end());
    return run_process(argv);
  };
  const fs::path w = root_ / "w";
  const auto first = run_pruning(w);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("pruned the snapshots of shear/0 of base"), std::string::npos)
      << first.output;
  std::size_t left = 0;
  for (const auto& entry : fs::recursive_directory_iterator(w / "stages")) {
    left += entry.path().parent_path().filename() == "snapshots" && entry.is_regular_file();
  }
  EXPECT_EQ(left, 0u);
  const auto again = run_pruning(w);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output.find("recomputing"), std::string::npos) << again.output;
  // An analysis whose output is gone: --dry-run says the segment runs again, and it does.
  const auto key = run_process({kGsx, "query", "-w", w.string(), "--format", "csv",
                                "SELECT stage_key FROM run_stages WHERE role = 'analyze/0'"});
  const std::string analyze_key = key.output.substr(key.output.find('\n') + 1, 64);
  fs::remove(w / "stages" / analyze_key / "manifest.json");
  const auto dry = run_pruning(w, {"--dry-run"});
  EXPECT_NE(dry.output.find("its snapshots were pruned and analyze/0 of base needs them"),
            std::string::npos)
      << dry.output;
  const auto restored = run_pruning(w);
  ASSERT_EQ(restored.exit_code, 0) << restored.output;
  EXPECT_EQ(dump_results(w / "gsx.sqlite"), dump_results(reference / "gsx.sqlite"));
  const auto rerun = run_pruning(w, {"--rerun", "analyze/0 of base"});
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_NE(rerun.output.find("its snapshots were pruned and analyze/0 of base needs them"),
            std::string::npos)
      << rerun.output;
  EXPECT_EQ(dump_results(w / "gsx.sqlite"), dump_results(reference / "gsx.sqlite"));
}

TEST_F(EngineRun, SigtermCheckpointsTheShearAndResumesBitIdentically) {
  const fs::path reference = root_ / "reference";
  ASSERT_EQ(run(reference).exit_code, 0);
  const fs::path w = root_ / "w";
  const pid_t pid = start_process({kGsx, "run", experiment_.string(), "--workdir", w.string(),
                                   "--jobs", "1", "--progress", "log"},
                                  root_ / "term.out");
  // Wait until a shear segment is running, then ask the run to stop. The wait is long: under
  // the sanitizers on a busy machine packing and consolidation took more than 30 s.
  const fs::path db = w / "gsx.sqlite";
  bool shearing = false;
  for (int i = 0; i < 6000 && !shearing; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    try {
      shearing = count_rows(db,
                            "SELECT count(*) FROM stages WHERE kind = 'shear' AND status = "
                            "'running'") > 0;
    } catch (const std::exception&) {
      // The database is not there, or not migrated, yet.
    }
  }
  if (!shearing) {
    ::kill(pid, SIGKILL);
    wait_process(pid);
  }
  ASSERT_TRUE(shearing) << "no shear stage was running within 5 minutes";
  // A stop before the shear's first steps (its worker still loading the consolidated layer, which
  // under load takes a while) leaves nothing to checkpoint: wait for its first rows.
  const auto stepping = [&] {
    std::error_code error;  // files come and go while the run writes
    for (fs::recursive_directory_iterator it(w / "stages", error), end; !error && it != end;
         it.increment(error)) {
      if (it->path().filename() == "time_series.tsv" &&
          it->path().parent_path().filename() == "work" && fs::file_size(it->path(), error) > 0) {
        return true;
      }
    }
    return false;
  };
  for (int i = 0; i < 6000 && !stepping(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(pid, SIGTERM);
  EXPECT_EQ(wait_process(pid), 130);
  bool checkpoint = false;
  for (const auto& entry : fs::recursive_directory_iterator(w / "stages")) {
    checkpoint = checkpoint || entry.path().filename() == "resume.json";
  }
  EXPECT_TRUE(checkpoint);
  ASSERT_EQ(run(w).exit_code, 0);
  EXPECT_EQ(dump_results(db), dump_results(reference / "gsx.sqlite"));
}

}  // namespace
}  // namespace gsx::testing

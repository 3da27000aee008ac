// The slurm executor against a real slurmctld and slurmd (scripts/slurm-local.sh starts a
// one-node cluster; CI does). With the synthetic stage kinds: submission without a head process,
// a second run that submits nothing twice, a killed orchestrator, failures, scancel and time
// limits of a running shear, paths with spaces and quotes; with the real gsx: the quickstart
// through SLURM gives the same bits as the local executor. Without a cluster the tests skip,
// unless GSX_REQUIRE_SLURM is set (scripts/test.sh sets it once it has started one).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "gsx_process.hpp"
#include "util/atomic_file.hpp"

namespace gsx::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const std::string kSynthetic = GSX_SYNTHETIC_BINARY;
const std::string kGsx = GSX_BINARY;
const std::string kTinyLayer = GSX_TINY_LAYER;

bool slurm_is_up() {
  const auto ping = run_process({"/bin/sh", "-c", "scontrol ping 2>&1"});
  return ping.exit_code == 0 && ping.output.find("is UP") != std::string::npos;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool wait_for(const std::function<bool()>& condition, std::chrono::seconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(100ms);
  }
  return condition();
}

class Slurm : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!slurm_is_up()) {
      if (std::getenv("GSX_REQUIRE_SLURM") != nullptr) {
        FAIL() << "no SLURM controller answers (scripts/slurm-local.sh start)";
      }
      GTEST_SKIP() << "no SLURM cluster (scripts/slurm-local.sh start)";
    }
    // Spaces and quotes in every path the jobs see: workdir, stage directories, experiment.
    root_ = fs::temp_directory_path() /
            ("gsx slurm " + std::to_string(::getpid()) + " it's \"" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name() + "\"");
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    for (const auto& w : workdirs_) run_process({kSynthetic, "cancel", "--workdir", w.string()});
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  // A sweep of `stresses` with three shear segments per run, or one when `segments` is 1.
  fs::path experiment(const std::vector<std::string>& stresses, const std::string& execution = "",
                      int segments = 3) {
    std::string list;
    for (const auto& s : stresses) list += (list.empty() ? "\"" : ", \"") + s + "\"";
    const fs::path path = root_ / "sweep it's.json";
    std::ofstream(path) << R"({
      "name": "slurm-it",
      "base": {
        "particles": {"count": 300},
        "box": {"lx": "2 mm", "ly": "0.5 mm", "lz": "0.8 mm"},
        "shear": {"velocity": "6 mm/s", "displacement": ")"
                        << (segments == 1 ? "0.01" : "0.03")
                        << R"( mm", "segment_displacement": "0.01 mm"},
        "outputs": {"sample_interval": "1 us", "snapshot_interval": "0.5 ms"}
      },
      "sweep": {"loading.confining_stress": [)"
                        << list << "]}"
                        << (execution.empty() ? "" : ",\n\"execution\": " + execution) << "}";
    return path;
  }
  fs::path workdir(const std::string& name) {
    workdirs_.push_back(root_ / name);
    return workdirs_.back();
  }
  ProcessResult gsx(const std::string& binary, const fs::path& experiment, const fs::path& workdir,
                    std::vector<std::string> extra = {},
                    const std::map<std::string, std::string>& env = {}) {
    std::vector<std::string> args{
        binary, "run", experiment.string(), "--workdir", workdir.string(), "--progress", "log"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_process(args, env);
  }
  ProcessResult synthetic(const fs::path& experiment, const fs::path& workdir,
                          std::vector<std::string> extra = {},
                          const std::map<std::string, std::string>& env = {}) {
    return gsx(kSynthetic, experiment, workdir, std::move(extra), env);
  }
  std::string local_results(const fs::path& experiment) {
    const fs::path w = workdir("local");
    const auto local = synthetic(experiment, w, {"--jobs", "2"});
    EXPECT_EQ(local.exit_code, 0) << local.output;
    return dump_results(w / "gsx.sqlite");
  }
  static std::int64_t done(const fs::path& w) {
    return count_rows(w / "gsx.sqlite", "SELECT count(*) FROM stages WHERE status = 'done'");
  }
  // The stage directory of the first stage of `kind` with a recorded job, once it has one.
  static fs::path stage_of_kind(const fs::path& w, const std::string& kind) {
    for (const auto& entry : fs::directory_iterator(w / "stages")) {
      if (read(entry.path() / "stage.json").find("\"kind\": \"" + kind + "\"") !=
              std::string::npos &&
          fs::exists(entry.path() / "slurm_job.json")) {
        return entry.path();
      }
    }
    return {};
  }
  static std::string job_of(const fs::path& stage) {
    const std::string record = read(stage / "slurm_job.json");
    const auto at = record.find("\"job_id\": \"") + 11;
    return record.substr(at, record.find('"', at) - at);
  }
  static std::string job_state(const std::string& job) {
    const auto out = run_process({"/bin/sh", "-c", "scontrol -o show job " + job});
    const auto at = out.output.find("JobState=");
    return at == std::string::npos ? ""
                                   : out.output.substr(at + 9, out.output.find(' ', at) - at - 9);
  }

  fs::path root_;
  std::vector<fs::path> workdirs_;
};

TEST_F(Slurm, SubmitsEveryStageAndReturnsThenARerunIngestsTheSameResultsAsLocal) {
  const fs::path e = experiment({"1 MPa", "2 MPa"});
  const std::string expected = local_results(e);
  const fs::path w = workdir("on slurm");
  const auto submitted = synthetic(e, w, {"--executor", "slurm"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  EXPECT_EQ(count(submitted.output, "submitted: "), 18u) << submitted.output;
  EXPECT_NE(submitted.output.find("18 queued on SLURM"), std::string::npos) << submitted.output;
  // No head process: the jobs finish on their own; the next gsx run only ingests.
  ASSERT_TRUE(wait_for(
      [&] {
        std::size_t manifests = 0;
        for (const auto& entry : fs::directory_iterator(w / "stages")) {
          manifests += fs::exists(entry.path() / "manifest.json");
        }
        return manifests == 18;
      },
      300s));
  const auto ingest = synthetic(e, w, {"--executor", "slurm"});
  ASSERT_EQ(ingest.exit_code, 0) << ingest.output;
  EXPECT_EQ(count(ingest.output, "submitted: "), 0u) << ingest.output;
  EXPECT_EQ(done(w), 18);
  EXPECT_EQ(dump_results(w / "gsx.sqlite"), expected);
}

TEST_F(Slurm, AJobTheSchedulerForgotIsResubmittedAndFinishedStagesAreNotRedone) {
  const fs::path e = experiment({"1 MPa"});
  const fs::path w = workdir("forgotten");
  ASSERT_EQ(synthetic(e, w, {"--executor", "slurm", "--follow"}).exit_code, 0);
  const std::string expected = dump_results(w / "gsx.sqlite");
  // The report's job as a restarted controller would leave it: an id SLURM never heard of, and
  // no manifest; every finished stage's job is forgotten too.
  const fs::path report = stage_of_kind(w, "report");
  fs::remove(report / "manifest.json");
  std::ofstream(report / "slurm_job.json")
      << R"({"job_id": "987654321", "depends_on": [], "submitted_at": "2026-01-01T00:00:00.000Z"})";
  const auto rerun = synthetic(e, w, {"--executor", "slurm", "--follow"});
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_NE(rerun.output.find("job 987654321 ended (forgotten)"), std::string::npos)
      << rerun.output;
  EXPECT_EQ(count(rerun.output, "submitted: "), 1u) << rerun.output;
  EXPECT_EQ(done(w), 10);
  EXPECT_EQ(dump_results(w / "gsx.sqlite"), expected);
}

TEST_F(Slurm, TheLocalExecutorRefusesAWorkdirWithQueuedJobs) {
  const fs::path e = experiment({"1 MPa"}, R"({"slurm": {"extra_args": ["--hold"]}})");
  const fs::path w = workdir("queued");
  ASSERT_EQ(synthetic(e, w, {"--executor", "slurm"}).exit_code, 0);
  const auto local = synthetic(e, w, {"--executor", "local"});
  EXPECT_EQ(local.exit_code, 4) << local.output;
  EXPECT_NE(local.output.find("queued or running on SLURM"), std::string::npos) << local.output;
}

TEST_F(Slurm, ASecondRunWhileJobsArePendingSubmitsNothingTwice) {
  // Held jobs stay pending until released.
  const fs::path e =
      experiment({"1 MPa"}, R"({"executor": "slurm", "slurm": {"extra_args": ["--hold"]}})");
  const fs::path w = workdir("held");
  const auto first = synthetic(e, w);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_EQ(count(first.output, "submitted: "), 10u) << first.output;
  // A job record cut short is rebuilt from the scheduler (the job's working directory is the
  // stage's) before anything is submitted.
  const fs::path pack = stage_of_kind(w, "pack");
  const std::string pack_job = job_of(pack);
  util::write_file_atomically(pack / "slurm_job.json", "{\"job_id\": ");
  const auto second = synthetic(e, w);
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_EQ(count(second.output, "submitted: "), 0u) << second.output;
  EXPECT_EQ(count(second.output, "is PENDING; not submitted again"), 10u) << second.output;
  EXPECT_NE(second.output.find("rebuilt from the scheduler (job " + pack_job + ")"),
            std::string::npos)
      << second.output;
  const auto status = run_process({kSynthetic, "status", "--workdir", w.string()});
  EXPECT_EQ(count(status.output, "queued"), 10u) << status.output;
  EXPECT_NE(status.output.find("slurm job " + job_of(stage_of_kind(w, "pack")) + " PENDING"),
            std::string::npos)
      << status.output;
  util::write_file_atomically(pack / "slurm_job.json", "not json");  // gsx cancel finds it too
  const auto cancel = run_process({kSynthetic, "cancel", "--workdir", w.string()});
  EXPECT_EQ(cancel.exit_code, 0) << cancel.output;
  EXPECT_NE(cancel.output.find("cancelled 10 job(s)"), std::string::npos) << cancel.output;
  EXPECT_TRUE(wait_for([&] { return job_state(pack_job) == "CANCELLED"; }, 30s));
}

TEST_F(Slurm, AnOrchestratorKilledAfterSubmittingIsCompletedByTheNextRun) {
  const fs::path e = experiment({"1 MPa", "2 MPa"});
  const std::string expected = local_results(e);
  const fs::path w = workdir("killed");
  const pid_t pid = start_process({kSynthetic, "run", e.string(), "--workdir", w.string(),
                                   "--executor", "slurm", "--follow", "--progress", "log"},
                                  root_ / "follow.out");
  ASSERT_TRUE(
      wait_for([&] { return count(read(root_ / "follow.out"), "submitted: ") == 18; }, 120s));
  ::kill(pid, SIGKILL);
  wait_process(pid);
  const auto rerun = synthetic(e, w, {"--executor", "slurm", "--follow"});
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_EQ(done(w), 18);
  EXPECT_EQ(dump_results(w / "gsx.sqlite"), expected);
  EXPECT_EQ(count_rows(w / "gsx.sqlite", "SELECT max(attempts) FROM stages"), 1);
}

TEST_F(Slurm, AFailedStageIsReportedWithItsLogAndItsDependantsCancelled) {
  const fs::path e = experiment({"1 MPa", "2 MPa"});
  const fs::path w = workdir("failing");
  const auto result =
      synthetic(e, w, {"--executor", "slurm", "--follow"}, {{"GSX_SYNTHETIC_FAIL", "consolidate"}});
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("synthetic failure of consolidate"), std::string::npos)
      << result.output;
  const fs::path db = w / "gsx.sqlite";
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM stages WHERE status = 'failed'"), 1);
  // Its 3 shear, 3 analyze, events and the report; the other run finished.
  EXPECT_EQ(count_rows(db, "SELECT count(*) FROM stages WHERE status = 'skipped'"), 8);
  EXPECT_EQ(done(w), 1 + 8);
  // Their jobs never ran: SLURM cancelled them.
  const fs::path report = stage_of_kind(w, "report");
  ASSERT_FALSE(report.empty());
  EXPECT_TRUE(wait_for([&] { return job_state(job_of(report)) == "CANCELLED"; }, 30s));
  EXPECT_FALSE(fs::exists(report / "manifest.json"));
  const auto again = synthetic(e, w, {"--executor", "slurm", "--follow"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(done(w), 18);
}

TEST_F(Slurm, ScancelOfARunningShearThenRunContinuesFromItsCheckpoint) {
  const fs::path e = experiment({"1 MPa"});
  const std::string expected = local_results(e);
  const fs::path w = workdir("scancel");
  const std::map<std::string, std::string> slow{{"GSX_SYNTHETIC_CHUNK_MS", "700"}};
  ASSERT_EQ(synthetic(e, w, {"--executor", "slurm"}, slow).exit_code, 0);
  fs::path shear;
  ASSERT_TRUE(wait_for(
      [&] {
        shear = stage_of_kind(w, "shear");
        return !shear.empty() && fs::exists(shear / "work" / "resume.json");
      },
      180s));
  const std::string job = job_of(shear);
  run_process({"/bin/sh", "-c", "scancel " + job});
  ASSERT_TRUE(wait_for([&] { return job_state(job) == "CANCELLED"; }, 60s));
  const auto rerun = synthetic(e, w, {"--executor", "slurm", "--follow"}, slow);
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_NE(rerun.output.find("job " + job + " ended (CANCELLED"), std::string::npos)
      << rerun.output;
  EXPECT_NE(read(shear / "stage.log").find("resumes from its checkpoint at row"), std::string::npos)
      << read(shear / "stage.log");
  EXPECT_EQ(dump_results(w / "gsx.sqlite"), expected);
}

TEST_F(Slurm, AShearAtItsTimeLimitCheckpointsAndIsResubmitted) {
  // One shear segment of 5 chunks of 10 s under a 1-minute limit, SIGTERM 30 s before it: the
  // first job checkpoints and exits, the second continues. SLURM checks limits every ~30 s.
  const fs::path e = experiment(
      {"1 MPa"}, R"({"slurm": {"time_limit": {"shear": "1 min"}, "signal_before_limit": "30 s"}})",
      1);
  const std::string expected = local_results(e);
  const fs::path w = workdir("time limit");
  const auto result =
      synthetic(e, w, {"--executor", "slurm", "--follow"}, {{"GSX_SYNTHETIC_CHUNK_MS", "10000"}});
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("interrupted: shear"), std::string::npos) << result.output;
  EXPECT_NE(read(stage_of_kind(w, "shear") / "stage.log").find("resumes from its checkpoint"),
            std::string::npos);
  EXPECT_EQ(dump_results(w / "gsx.sqlite"), expected);
}

// The real engine's every stage kind (tests/integration/tiny_layer.json: a layer of 100 grains
// sheared in two segments), once locally and once as SLURM jobs.
TEST_F(Slurm, ARealLayerThroughSlurmGivesTheSameBitsAsTheLocalExecutor) {
  const fs::path local = workdir("tiny local");
  const auto a =
      run_process({kGsx, "run", kTinyLayer, "--workdir", local.string(), "--progress", "log"});
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const fs::path slurm = workdir("tiny slurm");
  const auto b = run_process({kGsx, "run", kTinyLayer, "--workdir", slurm.string(), "--progress",
                              "log", "--executor", "slurm", "--follow"});
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(dump_results(slurm / "gsx.sqlite"), dump_results(local / "gsx.sqlite"));
}

}  // namespace
}  // namespace gsx::testing

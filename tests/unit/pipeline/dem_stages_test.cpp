// The engine-backed stage kinds (stages/engine_stages.hpp) run directly on a tiny layer, as a
// worker runs them: each reads only its parameters and its inputs' directories, publishes its
// artifacts and tables; shear segments continue each other (time, snapshot numbering); a shear
// segment stopped on request and run again ends with the bytes of one never stopped.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <gsx/dem/layer.hpp>
#include <gsx/dem/world.hpp>
#include <map>
#include <sstream>

#include "dag/plan.hpp"
#include "experiment/experiment.hpp"
#include "layer/snapshot_file.hpp"
#include "layer/time_series.hpp"
#include "stages/engine_stages.hpp"
#include "util/atomic_file.hpp"
#include "util/tsv.hpp"

namespace gsx::stages {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

experiment::Experiment tiny_experiment(const json& outputs_too = json::object()) {
  json d = json::parse(R"({
    "name": "tiny",
    "base": {
      "seed": 2,
      "material": {"youngs_modulus": "20 GPa"},
      "particles": {"count": 100},
      "box": {"lx": "1 mm", "ly": "0.5 mm", "lz": "0.5 mm"},
      "consolidation": {"max_duration": "0.4 ms"},
      "shear": {"velocity": "50 mm/s", "displacement": "40 um", "segment_displacement": "20 um"},
      "timestep": "27 ns",
      "outputs": {"sample_interval": "2.7 us", "snapshot_interval": "0.1 ms"}
    }
  })");
  d["base"]["outputs"].update(outputs_too);
  return experiment::parse_experiment(d.dump(), "tiny.json");
}

class DemStages : public ::testing::Test {
 protected:
  fs::path root = fs::temp_directory_path() / ("gsx_dem_stages_" + std::to_string(::getpid()));
  experiment::Experiment experiment = tiny_experiment();
  dag::Plan plan = dag::build_plan(experiment, "test");
  StageKindRegistry kinds;
  std::atomic<bool> stop{false};

  void SetUp() override { register_engine_stages(kinds); }
  void TearDown() override { fs::remove_all(root); }

  const dag::Stage& stage(const std::string& role) const {
    for (const auto& s : plan.stages()) {
      if (s.placements.front().role == role) return s;
    }
    throw std::runtime_error("no stage " + role);
  }

  // Runs a stage in <workdir>/stages/<key> as the worker would; returns its context.
  std::unique_ptr<StageContext> run(const fs::path& workdir, const std::string& role) {
    const dag::Stage& s = stage(role);
    const StageSpec spec{s.key, s.kind, s.params, s.inputs, 1, "test"};
    const fs::path dir = workdir / s.key;
    fs::create_directories(dir);
    util::write_file_atomically(dir / kStageSpecFile, spec.to_json().dump());
    std::vector<StageInput> inputs;
    for (const auto& key : s.inputs) {
      inputs.push_back(
          {StageSpec::from_json(json::parse(util::read_text_file(workdir / key / kStageSpecFile))),
           workdir / key});
    }
    auto context = std::make_unique<StageContext>(dir, spec, std::move(inputs), stop);
    (*kinds.find(s.kind))(*context);
    return context;
  }

  void run_chain(const fs::path& workdir) {
    for (const char* role : {"pack", "consolidate", "shear/0"}) run(workdir, role);
  }
};

TEST_F(DemStages, EachKindPublishesItsArtifactsAndTables) {
  const fs::path w = root / "a";
  const auto pack = run(w, "pack");
  ASSERT_EQ(pack->artifacts().size(), 1u);
  EXPECT_EQ(pack->artifacts()[0].path, "layer.ckpt");

  const auto consolidate = run(w, "consolidate");
  EXPECT_EQ(consolidate->tables().at("time_series"), "time_series.tsv");
  const util::TsvTable rows = util::read_tsv(consolidate->directory() / "time_series.tsv");
  EXPECT_EQ(util::tsv_line(rows.header), layer::time_series_header());
  EXPECT_GT(rows.rows.size(), 10u);

  const auto first = run(w, "shear/0");
  const auto second = run(w, "shear/1");
  const json a = json::parse(util::read_text_file(first->directory() / "segment.json"));
  const json b = json::parse(util::read_text_file(second->directory() / "segment.json"));
  EXPECT_EQ(a["first_snapshot"], 0);
  // Every 3704 steps (0.1 ms) from the start of shear; segments of 14815 steps (0.4 ms).
  EXPECT_EQ(a["snapshot_count"], 3);
  EXPECT_EQ(b["first_snapshot"], 3);
  EXPECT_EQ(b["snapshot_count"], 4);
  EXPECT_EQ(b["shear_start_time"], a["shear_start_time"]);
  EXPECT_EQ(b["snapshots"][0], "snapshots/" + layer::snapshot_name(3));
  const layer::SnapshotData snap =
      layer::read_snapshot(second->directory() / b["snapshots"][0].get<std::string>());
  EXPECT_EQ(snap.grain_count, 100u);
  const auto t0 = util::read_tsv(first->directory() / "time_series.tsv").numbers("time");
  const auto t1 = util::read_tsv(second->directory() / "time_series.tsv").numbers("time");
  EXPECT_GT(t1.front(), t0.back());  // one clock since the start of shear
  EXPECT_NEAR(t0.back() + 2.7e-6, t1.front(), 1e-9);
  EXPECT_FALSE(fs::exists(second->directory() / "work"));  // the driver's files are gone
}

TEST_F(DemStages, AStoppedSegmentRunAgainEndsWithTheBytesOfOneNeverStopped) {
  run_chain(root / "straight");
  run(root / "straight", "shear/1");
  run_chain(root / "stopped");
  stop = true;  // the driver saves a resume point after its first chunk of steps
  EXPECT_THROW(run(root / "stopped", "shear/1"), StageInterrupted);
  const fs::path dir = root / "stopped" / stage("shear/1").key;
  EXPECT_TRUE(fs::exists(dir / "work" / "resume.json"));
  stop = false;
  run(root / "stopped", "shear/1");
  const fs::path straight = root / "straight" / stage("shear/1").key;
  for (const char* file : {"time_series.tsv", "segment.json", "snapshots/snapshot_000006.tsv"}) {
    EXPECT_EQ(util::read_text_file(straight / file), util::read_text_file(dir / file)) << file;
  }
}

// A resume point whose files were damaged after it was saved (a truncated time series, an edited
// checkpoint, digits changed in a snapshot: issue 15's silently wrong result) is dropped: the
// segment starts again and ends with the bytes of one never stopped, instead of continuing from
// wrong data.
TEST_F(DemStages, ADamagedResumePointStartsTheSegmentAgain) {
  run_chain(root / "straight");
  run(root / "straight", "shear/1");
  const fs::path straight = root / "straight" / stage("shear/1").key;
  for (const std::string damage : {"truncated rows", "edited checkpoint", "edited snapshot"}) {
    const fs::path w = root / ("damaged " + damage);
    run_chain(w);
    stop = true;
    EXPECT_THROW(run(w, "shear/1"), StageInterrupted);
    stop = false;
    const fs::path work = w / stage("shear/1").key / "work";
    if (damage == "truncated rows") {
      fs::resize_file(work / "time_series.tsv", fs::file_size(work / "time_series.tsv") / 2);
    } else if (damage == "edited snapshot") {  // digits changed in a snapshot the segment wrote
      fs::path snapshot;
      for (const auto& entry : fs::directory_iterator(work / "snapshots")) snapshot = entry.path();
      ASSERT_FALSE(snapshot.empty());
      std::string bytes = util::read_text_file(snapshot);
      const std::size_t digit = bytes.find_first_of("123456789", bytes.size() / 2);
      bytes[digit] = bytes[digit] == '9' ? '1' : static_cast<char>(bytes[digit] + 1);
      util::write_file_atomically(snapshot, bytes);
    } else {
      const json r = json::parse(util::read_text_file(work / "resume.json"));
      std::string bytes = util::read_text_file(work / r["checkpoint"].get<std::string>());
      bytes[bytes.size() / 2] ^= 0x5a;
      util::write_file_atomically(work / r["checkpoint"].get<std::string>(), bytes);
    }
    run(w, "shear/1");
    const fs::path dir = w / stage("shear/1").key;
    for (const char* file : {"time_series.tsv", "segment.json", "snapshots/snapshot_000006.tsv"}) {
      EXPECT_EQ(util::read_text_file(straight / file), util::read_text_file(dir / file))
          << damage << ": " << file;
    }
  }
}

// Two resume points are kept: when the newest is damaged (an edited checkpoint, a resume.json that
// is no longer JSON), the segment goes back to the one before it instead of to its start, and
// still ends with the bytes of one never stopped.
TEST_F(DemStages, ADamagedNewestResumePointFallsBackToThePreviousOne) {
  run_chain(root / "straight");
  run(root / "straight", "shear/1");
  const fs::path straight = root / "straight" / stage("shear/1").key;
  for (const std::string damage : {"edited checkpoint", "resume.json not JSON"}) {
    const fs::path w = root / ("damaged " + damage);
    run_chain(w);
    stop = true;  // stopped after the first chunk of steps, then after the second
    EXPECT_THROW(run(w, "shear/1"), StageInterrupted);
    EXPECT_THROW(run(w, "shear/1"), StageInterrupted);
    stop = false;
    const fs::path work = w / stage("shear/1").key / "work";
    const json newest = json::parse(util::read_text_file(work / "resume.json"));
    const json previous = json::parse(util::read_text_file(work / "resume.previous.json"));
    ASSERT_GT(newest["steps_done"], previous["steps_done"]);
    ASSERT_TRUE(fs::exists(work / previous["checkpoint"].get<std::string>()));
    if (damage == "edited checkpoint") {
      const fs::path checkpoint = work / newest["checkpoint"].get<std::string>();
      std::string bytes = util::read_text_file(checkpoint);
      bytes[bytes.size() / 2] ^= 0x5a;
      util::write_file_atomically(checkpoint, bytes);
    } else {
      util::write_file_atomically(work / "resume.json", "{\"steps_done\": 40");
    }
    // The bytes alone would not tell the previous point from a start again: the log does.
    std::ostringstream log;
    const auto default_logger = spdlog::default_logger();
    spdlog::set_default_logger(std::make_shared<spdlog::logger>(
        "test", std::make_shared<spdlog::sinks::ostream_sink_st>(log)));
    run(w, "shear/1");
    spdlog::set_default_logger(default_logger);
    EXPECT_NE(log.str().find("trying the one before it"), std::string::npos) << log.str();
    EXPECT_NE(log.str().find(fmt::format("resuming the shear at step {} ",
                                         previous["steps_done"].get<std::uint64_t>())),
              std::string::npos)
        << log.str();
    const fs::path dir = w / stage("shear/1").key;
    for (const char* file : {"time_series.tsv", "segment.json", "snapshots/snapshot_000006.tsv"}) {
      EXPECT_EQ(util::read_text_file(straight / file), util::read_text_file(dir / file))
          << damage << ": " << file;
    }
  }
}

// Snapshots through slips (outputs.slip_snapshot_interval) come on top of the regular ones, in
// time order, and a stopped and resumed segment takes the same ones.
TEST_F(DemStages, SlipSnapshotsAreExtraAndTheSameInAResumedSegment) {
  const std::size_t regular = 4;  // shear/1 without slip snapshots (the test above)
  experiment =
      tiny_experiment({{"slip_snapshot_interval", "5.4 us"}, {"slip_trigger_drop", 0.002}});
  plan = dag::build_plan(experiment, "test");
  run_chain(root / "straight");
  const auto straight = run(root / "straight", "shear/1");
  const json segment = json::parse(util::read_text_file(straight->directory() / "segment.json"));
  const std::size_t count = segment["snapshot_count"].get<std::size_t>();
  EXPECT_GT(count, regular);
  double previous = -1;
  for (const auto& name : segment["snapshots"]) {
    const layer::SnapshotData s =
        layer::read_snapshot(straight->directory() / name.get<std::string>());
    EXPECT_GT(s.time, previous) << name;
    previous = s.time;
  }
  run_chain(root / "stopped");
  stop = true;
  EXPECT_THROW(run(root / "stopped", "shear/1"), StageInterrupted);
  stop = false;
  const auto resumed = run(root / "stopped", "shear/1");
  EXPECT_EQ(util::read_text_file(straight->directory() / "segment.json"),
            util::read_text_file(resumed->directory() / "segment.json"));
  for (const auto& name : segment["snapshots"]) {
    EXPECT_EQ(util::read_text_file(straight->directory() / name.get<std::string>()),
              util::read_text_file(resumed->directory() / name.get<std::string>()))
        << name;
  }
}

// A continued run (experiment/continuation.hpp): the tiny layer's state after its first segment
// sheared on at half the velocity with a heavier plate and denser samples. Its segment continues
// the source's clock, displacement and snapshot numbering at the new speed and mass, and a stopped
// and resumed continuation ends with the bytes of one never stopped.
TEST_F(DemStages, AContinuedRunShearsOnFromItsSourcesStateAtItsOwnDrive) {
  json d = json::parse(R"({"from_displacement": "20 um", "shear": {"velocity": "25 mm/s",
      "displacement": "20 um"}, "plates": {"mass": "2e-7 kg"},
      "outputs": {"sample_interval": "1.35 us"}})");
  json document = tiny_experiment().canonical;
  document["base"]["continuation"] = d;
  experiment = experiment::parse_experiment(document.dump(), "continued.json");
  plan = dag::build_plan(experiment, "test");
  for (const char* role : {"pack", "consolidate", "source/shear/0"}) run(root / "straight", role);
  const fs::path source = root / "straight" / stage("source/shear/0").key;
  const auto continued = run(root / "straight", "shear/1");
  const json a = json::parse(util::read_text_file(source / "segment.json"));
  const json b = json::parse(util::read_text_file(continued->directory() / "segment.json"));
  EXPECT_EQ(b["first_snapshot"], a["snapshot_count"]);
  EXPECT_EQ(b["shear_start_time"], a["shear_start_time"]);
  const auto before = util::read_tsv(source / "time_series.tsv");
  const auto after = util::read_tsv(continued->directory() / "time_series.tsv");
  const auto t = after.numbers("time");
  const auto x = after.numbers("shear_displacement");
  EXPECT_NEAR(t.front(), before.numbers("time").back() + 1.35e-6, 1e-9);
  EXPECT_NEAR(x.front(), 20e-6, 1e-7);  // the source's end
  EXPECT_NEAR(x.back() - x.front(), 0.025 * (t.back() - t.front()), 1e-12);
  EXPECT_NEAR(t[1] - t[0], 1.35e-6, 1e-12);
  const dem::ShearedLayer layer = dem::ShearedLayer::load(continued->directory() / "layer.ckpt");
  EXPECT_EQ(layer.world().bodies()[1].mass, 2e-7);

  for (const char* role : {"pack", "consolidate", "source/shear/0"}) run(root / "stopped", role);
  stop = true;
  EXPECT_THROW(run(root / "stopped", "shear/1"), StageInterrupted);
  stop = false;
  const auto resumed = run(root / "stopped", "shear/1");
  for (const char* file : {"time_series.tsv", "segment.json", "layer.ckpt"}) {
    EXPECT_EQ(util::read_text_file(continued->directory() / file),
              util::read_text_file(resumed->directory() / file))
        << file;
  }
}

}  // namespace
}  // namespace gsx::stages

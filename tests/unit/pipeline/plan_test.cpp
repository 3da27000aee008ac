// The DAG: shared stages, segment chains, analysis per segment, what a parameter change reaches.
#include "dag/plan.hpp"

#include <gtest/gtest.h>

#include <gsx/network/analysis_version.hpp>
#include <set>

#include "dag/plan_format.hpp"
#include "test_experiments.hpp"

namespace gsx::dag {
namespace {

using nlohmann::json;

experiment::Experiment sweep_experiment() {
  json d = testing::small_experiment();
  d["sweep"] = {{"loading.confining_stress", {"1 MPa", "10 MPa", "100 MPa"}}};
  return experiment::parse_experiment(d.dump(), "t.json");
}

std::size_t count_kind(const Plan& plan, StageKind kind) {
  std::size_t n = 0;
  for (const auto& s : plan.stages()) n += s.kind == kind;
  return n;
}

TEST(Plan, OnePackingServesTheWholeConfinementSweep) {
  const Plan plan = build_plan(sweep_experiment(), "v1");
  // 1 pack + 3 x (consolidate + 3 shear + 3 analyze + events) + 1 report
  EXPECT_EQ(plan.size(), 1u + 3u * 8u + 1u);
  EXPECT_EQ(count_kind(plan, StageKind::pack), 1u);
  EXPECT_EQ(plan.stage(0).placements.size(), 3u);
  EXPECT_EQ(count_kind(plan, StageKind::shear), 9u);
  EXPECT_EQ(count_kind(plan, StageKind::report), 1u);
}

// An imported run (cli/import_command.cpp): its files stand for pack, consolidate and shear.
experiment::Experiment imported_experiment(const std::string& atoms_sha256) {
  experiment::Experiment e;
  e.name = "imported";
  experiment::RunSpec run;
  run.label = "liggghts";
  run.config = {{"import", {{"engine", "liggghts"}, {"atoms", {{"sha256", atoms_sha256}}}}},
                {"box", {{"lx", 1e-3}, {"ly", 2e-3}, {"lz", 1e-3}}},
                {"outputs",
                 {{"vtk", true},
                  {"sample_interval", 1e-5},
                  {"snapshot_interval", 1e-5},
                  {"slip_snapshot_interval", 0.0}}},
                {"analysis", {{"min_mu_drop", 0.01}}}};
  e.runs.push_back(run);
  return e;
}

TEST(Plan, AnImportedRunHasAnImportStageInPlaceOfPackConsolidateAndShear) {
  const Plan plan = build_plan(imported_experiment("aa"), "v1");
  ASSERT_EQ(plan.size(), 4u);
  EXPECT_EQ(plan.stage(0).kind, StageKind::import);
  EXPECT_TRUE(plan.stage(0).inputs.empty());
  EXPECT_EQ(plan.stage(0).placements.at(0).role, "import");
  EXPECT_EQ(plan.stage(1).kind, StageKind::analyze);
  EXPECT_EQ(plan.stage(1).placements.at(0).role, "analyze/0");
  EXPECT_EQ(plan.stage(1).inputs, std::vector<std::string>{plan.stage(0).key});
  EXPECT_EQ(plan.stage(2).kind, StageKind::events);
  EXPECT_EQ(plan.stage(2).inputs, (std::vector<std::string>{plan.stage(0).key, plan.stage(1).key}));
  EXPECT_EQ(plan.stage(3).kind, StageKind::report);
  // Other files: every key changes.
  const Plan other = build_plan(imported_experiment("bb"), "v1");
  for (std::size_t i = 0; i < plan.size(); ++i) EXPECT_NE(plan.stage(i).key, other.stage(i).key);
}

TEST(Plan, StagesComeAfterTheirInputs) {
  const Plan plan = build_plan(sweep_experiment(), "v1");
  for (std::size_t i = 0; i < plan.size(); ++i) {
    for (std::size_t input : plan.input_indices(i)) EXPECT_LT(input, i);
  }
}

TEST(Plan, AnalysisOfASegmentNeedsOnlyThatSegment) {
  const Plan plan = build_plan(sweep_experiment(), "v1");
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const auto& s = plan.stage(i);
    if (s.kind != StageKind::analyze) continue;
    ASSERT_EQ(s.inputs.size(), 1u);
    EXPECT_EQ(plan.stage(*plan.find(s.inputs[0])).kind, StageKind::shear);
  }
}

TEST(Plan, ChangingShearVelocityKeepsPackAndConsolidation) {
  json d = testing::small_experiment();
  const Plan before = build_plan(experiment::parse_experiment(d.dump(), "a"), "v1");
  d["base"]["shear"]["velocity"] = "3 mm/s";
  const Plan after = build_plan(experiment::parse_experiment(d.dump(), "b"), "v1");
  std::set<std::string> old_keys;
  for (const auto& s : before.stages()) old_keys.insert(s.key);
  for (const auto& s : after.stages()) {
    const bool kept = old_keys.count(s.key) > 0;
    EXPECT_EQ(kept, s.kind == StageKind::pack || s.kind == StageKind::consolidate)
        << kind_name(s.kind);
  }
}

// Keys follow the physics, not its spelling: -0, "-0 N/m" and 0 are one rigid drive.
TEST(Plan, EqualValuesSpelledDifferentlyGiveTheSameKeys) {
  const auto keys_with = [](const std::string& field, const json& value) {
    json d = testing::small_experiment();
    d["base"]["shear"]["drive_stiffness"] = field == "drive_stiffness" ? value : json(0);
    d["base"]["material"]["friction"] = field == "friction" ? value : json(0.5);
    const Plan plan = build_plan(experiment::parse_experiment(d.dump(), "a"), "v1");
    std::vector<std::string> keys;
    for (const auto& s : plan.stages()) keys.push_back(s.key);
    return keys;
  };
  const auto zero = keys_with("drive_stiffness", 0);
  EXPECT_EQ(keys_with("drive_stiffness", -0.0), zero);
  EXPECT_EQ(keys_with("drive_stiffness", "-0 N/m"), zero);
  EXPECT_EQ(keys_with("friction", -0.0), keys_with("friction", 0.0));
  EXPECT_NE(keys_with("friction", 0.9), zero);
}

TEST(Plan, ConsolidationFrictionChangesConsolidationOnAndOnlyWhenGiven) {
  // Absent, it is not in the stage parameters (the keys of existing workdirs stay valid).
  json d = testing::small_experiment();
  const Plan before = build_plan(experiment::parse_experiment(d.dump(), "a"), "v1");
  for (const auto& s : before.stages()) {
    if (s.kind == StageKind::consolidate) {
      EXPECT_FALSE(s.params["consolidation"].contains("friction"));
    }
  }
  d["base"]["consolidation"]["friction"] = 0;
  const Plan after = build_plan(experiment::parse_experiment(d.dump(), "b"), "v1");
  for (const auto& s : after.stages()) {
    EXPECT_EQ(before.find(s.key).has_value(), s.kind == StageKind::pack) << kind_name(s.kind);
    if (s.kind == StageKind::consolidate) {
      EXPECT_EQ(s.params["consolidation"]["friction"], 0);
    }
  }
}

TEST(Plan, ExtendingTheShearReusesFinishedSegments) {
  json d = testing::small_experiment();
  const Plan before = build_plan(experiment::parse_experiment(d.dump(), "a"), "v1");
  d["base"]["shear"]["displacement"] = "0.05 mm";
  const Plan after = build_plan(experiment::parse_experiment(d.dump(), "b"), "v1");
  std::size_t shared = 0;
  for (const auto& s : after.stages()) shared += before.find(s.key).has_value();
  // pack, consolidate, 3 shear and 3 analyze stages are the same; events and report are new.
  EXPECT_EQ(shared, 8u);
  EXPECT_EQ(count_kind(after, StageKind::shear), 5u);
}

TEST(Plan, AnalyzeStagesCarryTheAnalysisVersion) {
  // The network analysis's version is a parameter of the analyze and events stages only: a new
  // analysis re-runs them (and the report, which reads them) but not the DEM stages.
  const Plan plan = build_plan(sweep_experiment(), "v1");
  for (const auto& s : plan.stages()) {
    const bool analysis = s.kind == StageKind::analyze || s.kind == StageKind::events;
    EXPECT_EQ(s.params.contains("analysis_version"), analysis) << kind_name(s.kind);
    if (analysis) {
      EXPECT_EQ(s.params["analysis_version"], gsx::network::kAnalysisVersion);
    }
  }
}

TEST(Plan, PhysicsVersionEntersEveryKey) {
  const auto e = sweep_experiment();
  const Plan a = build_plan(e, "v1");
  const Plan b = build_plan(e, "v2");
  for (const auto& s : b.stages()) EXPECT_FALSE(a.find(s.key).has_value());
}

TEST(Plan, FormatsAsTextAndDot) {
  const auto e = sweep_experiment();
  const Plan plan = build_plan(e, "v1");
  const std::string dot = format_plan_dot(plan, e);
  EXPECT_EQ(dot.rfind("digraph \"small\" {", 0), 0u);
  EXPECT_NE(dot.find("->"), std::string::npos);
  const std::string text = format_plan_text(plan, e);
  EXPECT_NE(text.find("experiment small: 3 run(s), 26 stage(s)"), std::string::npos);
  EXPECT_NE(text.find("pack of loading.confining_stress=1e+06 (+2 more runs)"), std::string::npos);
}

TEST(Plan, SegmentCountRoundsUpWithoutRoundingNoise) {
  EXPECT_EQ(shear_segment_count(
                json{{"shear", {{"displacement", 0.1e-3}, {"segment_displacement", 0.02e-3}}}}),
            5u);
  EXPECT_EQ(shear_segment_count(
                json{{"shear", {{"displacement", 0.11e-3}, {"segment_displacement", 0.02e-3}}}}),
            6u);
}

// A velocity-step series: the small experiment's run continued from its state at 0.02 mm (the
// end of its second segment) at two slower drives, with coarser snapshots.
json continued_experiment() {
  json d = testing::small_experiment();
  d["base"]["continuation"] = {{"from_displacement", "0.02 mm"},
                               {"shear", {{"displacement", "0.02 mm"}}},
                               {"outputs", {{"snapshot_interval", "0.2 ms"}}}};
  d["sweep"] = {{"continuation.shear.velocity", {"3 mm/s", "1.5 mm/s"}}};
  return d;
}

const Stage& placed(const Plan& plan, std::size_t run, const std::string& role) {
  for (const auto& s : plan.stages()) {
    for (const auto& p : s.placements) {
      if (p.run == run && p.role == role) return s;
    }
  }
  throw std::runtime_error("no stage " + role + " of run " + std::to_string(run));
}

TEST(Plan, AContinuedRunSharesItsSourcesStagesUpToItsState) {
  const Plan source = build_plan(
      experiment::parse_experiment(testing::small_experiment().dump(), "source.json"), "v1");
  const Plan continued =
      build_plan(experiment::parse_experiment(continued_experiment().dump(), "steps.json"), "v1");
  for (std::size_t run : {0u, 1u}) {
    EXPECT_EQ(placed(continued, run, "pack").key, placed(source, 0, "pack").key);
    EXPECT_EQ(placed(continued, run, "consolidate").key, placed(source, 0, "consolidate").key);
    for (int k : {0, 1}) {
      EXPECT_EQ(placed(continued, run, "source/shear/" + std::to_string(k)).key,
                placed(source, 0, "shear/" + std::to_string(k)).key);
    }
    // Its own segments continue the numbering, at its velocity and outputs, from segment 1.
    const Stage& first = placed(continued, run, "shear/2");
    EXPECT_EQ(first.inputs, std::vector<std::string>{placed(source, 0, "shear/1").key});
    EXPECT_EQ(first.params["segment"], 2);
    EXPECT_EQ(first.params["shear"]["velocity"], run == 0 ? 3e-3 : 1.5e-3);
    EXPECT_EQ(first.params["outputs"]["snapshot_interval"], 2e-4);
    EXPECT_EQ(first.params["shear"]["segment_displacement"], 1e-5);  // the source's
    EXPECT_FALSE(first.params.contains("plates"));
    EXPECT_EQ(placed(continued, run, "shear/3").inputs, std::vector<std::string>{first.key});
    EXPECT_THROW(placed(continued, run, "shear/4"), std::runtime_error);
    EXPECT_THROW(placed(continued, run, "analyze/1"), std::runtime_error);
    // Its events read its own segments and their analyses only.
    const Stage& events = placed(continued, run, "events");
    ASSERT_EQ(events.inputs.size(), 4u);
    EXPECT_EQ(events.inputs[0], first.key);
    EXPECT_EQ(events.params["outputs"]["snapshot_interval"], 2e-4);
  }
  // pack, consolidate and two segments serve both continuations: 4 + 2 x (2 shear, 2 analyze,
  // events) + report.
  EXPECT_EQ(continued.size(), 4u + 2u * 5u + 1u);
  const auto runs = experiment::parse_experiment(continued_experiment().dump(), "s").runs;
  EXPECT_EQ(runs[0].shear_velocity, 3e-3);
}

TEST(Plan, AChangeBeforeTheStateReachesTheContinuationAndOneAfterItDoesNot) {
  const json d = continued_experiment();
  const Plan plan = build_plan(experiment::parse_experiment(d.dump(), "a"), "v1");
  json earlier = d;
  earlier["base"]["shear"]["velocity"] = "5 mm/s";  // the source's drive
  const Plan changed_source = build_plan(experiment::parse_experiment(earlier.dump(), "b"), "v1");
  EXPECT_EQ(placed(changed_source, 0, "consolidate").key, placed(plan, 0, "consolidate").key);
  for (const char* role : {"source/shear/0", "shear/2", "shear/3", "analyze/3", "events"}) {
    EXPECT_NE(placed(changed_source, 0, role).key, placed(plan, 0, role).key) << role;
  }
  json later = d;
  later["base"]["continuation"]["plates"] = {{"mass", "1e-5 kg"}};
  const Plan heavier = build_plan(experiment::parse_experiment(later.dump(), "c"), "v1");
  EXPECT_EQ(placed(heavier, 0, "source/shear/1").key, placed(plan, 0, "source/shear/1").key);
  EXPECT_NE(placed(heavier, 0, "shear/2").key, placed(plan, 0, "shear/2").key);
  EXPECT_EQ(placed(heavier, 0, "shear/2").params["plates"]["mass"], 1e-5);
  EXPECT_FALSE(placed(heavier, 0, "shear/3").params.contains("plates"));  // the checkpoint has it
  // Twins perturbed with two seeds: the same source, other continuations.
  json twin = d;
  twin["base"]["continuation"]["perturbation"] = {{"amplitude", "1e-12 m"}, {"seed", 1}};
  const Plan one = build_plan(experiment::parse_experiment(twin.dump(), "d"), "v1");
  twin["base"]["continuation"]["perturbation"]["seed"] = 2;
  const Plan two = build_plan(experiment::parse_experiment(twin.dump(), "e"), "v1");
  EXPECT_EQ(placed(one, 0, "shear/2").params["perturbation"]["amplitude"], 1e-12);
  EXPECT_FALSE(placed(one, 0, "shear/3").params.contains("perturbation"));
  EXPECT_EQ(placed(one, 0, "source/shear/1").key, placed(two, 0, "source/shear/1").key);
  EXPECT_NE(placed(one, 0, "shear/2").key, placed(two, 0, "shear/2").key);
}
}  // namespace
}  // namespace gsx::dag

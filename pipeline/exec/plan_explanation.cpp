#include "exec/plan_explanation.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "dag/plan_format.hpp"
#include "exec/snapshot_pruning.hpp"
#include "stages/manifest.hpp"
#include "store/results_store.hpp"
#include "util/json_diff.hpp"

namespace gsx::exec {
namespace {

using stages::Manifest;
using stages::read_manifest;

std::string why_not_done(const dag::Stage& stage, const experiment::Experiment& experiment,
                         store::ResultsStore* store, const std::string& physics_version,
                         const std::unordered_map<std::string, store::StageRecord>& records) {
  if (const auto it = records.find(stage.key); it != records.end()) {
    const auto& r = it->second;
    if (r.status == store::StageStatus::failed)
      return fmt::format("failed before ({} attempt(s)); retry", r.attempts);
    if (r.attempts > 0) return "interrupted; resumes from its newest checkpoint";
  }
  if (store == nullptr) return "new";
  for (const auto& placement : stage.placements) {
    const auto previous =
        store->previous_stage(experiment.name, experiment.hash,
                              experiment.runs[placement.run].label, placement.run, placement.role);
    if (!previous || previous->key == stage.key) continue;
    const auto differences =
        util::json_differences(nlohmann::json::parse(previous->params_json), stage.params);
    if (!differences.empty()) {
      return fmt::format("invalidated by {}", fmt::join(differences, ", "));
    }
    if (previous->physics_version != physics_version) {
      return fmt::format("invalidated by the engine's physics version: {} -> {}",
                         previous->physics_version, physics_version);
    }
    if (previous->inputs != stage.inputs) return "invalidated: an input stage changed";
  }
  return "new";
}

}  // namespace

std::vector<StageExplanation> explain_plan(const dag::Plan& plan,
                                           const experiment::Experiment& experiment,
                                           const Workdir& workdir,
                                           const std::string& physics_version,
                                           stages::ArtifactCheck artifact_check,
                                           const std::vector<std::size_t>& rerun) {
  std::optional<store::ResultsStore> store;
  std::unordered_map<std::string, store::StageRecord> records;
  if (std::filesystem::exists(workdir.database())) {
    store.emplace(
        store::ResultsStore::open_read_only(workdir.database(), !workdir_in_use(workdir)));
    records = store->stage_records();
  }
  std::vector<StageExplanation> explanation;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const auto& stage = plan.stage(i);
    const auto dir = workdir.stage(stage.key);
    if (std::find(rerun.begin(), rerun.end(), i) != rerun.end()) {
      explanation.push_back({i, "run", "--rerun: recomputed from its start"});
      continue;
    }
    std::optional<Manifest> manifest;
    try {
      manifest = read_manifest(dir);
    } catch (const std::exception&) {
      explanation.push_back({i, "run", "its manifest is malformed"});
      continue;
    }
    if (manifest) {
      const auto damaged = stages::check_artifacts(dir, *manifest, artifact_check).damaged;
      if (!damaged.empty()) {
        explanation.push_back({i, "run", "artifact " + damaged.front() + " is damaged"});
        continue;
      }
      const auto it = records.find(stage.key);
      if (it != records.end() && it->second.status == store::StageStatus::done) {
        explanation.push_back({i, "done", "artifacts verified"});
      } else {
        explanation.push_back({i, "ingest", "finished; results not yet in the store"});
      }
      continue;
    }
    explanation.push_back(
        {i, "run",
         why_not_done(stage, experiment, store ? &*store : nullptr, physics_version, records)});
  }
  // A segment whose snapshots were pruned runs again when an analysis that reads it will
  // (exec/orchestrator.cpp, recompute_if_pruned_and_needed).
  for (auto& e : explanation) {
    if (plan.stage(e.stage).kind != dag::StageKind::shear || e.action != "done") continue;
    const auto manifest = read_manifest(workdir.stage(plan.stage(e.stage).key));
    if (!manifest || !has_pruned_artifacts(*manifest)) continue;
    for (std::size_t d : plan.dependents(e.stage)) {
      if (plan.stage(d).kind == dag::StageKind::analyze && explanation[d].action != "done") {
        e = {e.stage, "run",
             "its snapshots were pruned and " + dag::describe_stage(plan.stage(d), experiment) +
                 " needs them"};
        break;
      }
    }
  }
  return explanation;
}

std::string format_explanation(const dag::Plan& plan, const experiment::Experiment& experiment,
                               const std::vector<StageExplanation>& explanation) {
  std::size_t to_run = 0;
  std::string text;
  for (const auto& e : explanation) {
    const auto& stage = plan.stage(e.stage);
    if (e.action != "done") ++to_run;
    text +=
        fmt::format("{:<6} {}  {:<11} {}: {}\n", e.action, stage.key.substr(0, 12),
                    dag::kind_name(stage.kind), dag::describe_stage(stage, experiment), e.reason);
  }
  return text + fmt::format("{} of {} stage(s) would run or be ingested; nothing was written\n",
                            to_run, plan.size());
}

}  // namespace gsx::exec

#include "dag/plan.hpp"

#include <cmath>
#include <gsx/network/analysis_version.hpp>

#include "experiment/continuation.hpp"
#include "layer/configuration_paths.hpp"
#include "layer/layer_config.hpp"

namespace gsx::dag {
namespace {

using nlohmann::json;

// The parts of `config` that `paths`... name, nested as there.
template <typename... Paths>
json pick(const json& config, const Paths&... paths) {
  json out = json::object();
  (layer::pick_paths(config, paths, out), ...);
  return out;
}

// A shear segment's parameters but its index (layer/layer_config.hpp, kShearPaths): its length
// sets its steps (stages/shear_stage.cpp); VTK files are the analyze stages'.
json shear_parameters(const json& config) {
  constexpr std::array<std::string_view, 1> kSegment{"shear.segment_displacement"};
  json params = pick(config, layer::kShearPaths, kSegment);
  params["outputs"].erase(layer::kOutputsNotOfTheShear);
  // Without slip snapshots the margin is not read: it leaves the shear's key alone.
  if (params.at("outputs").at("slip_snapshot_interval").get<double>() == 0) {
    params["outputs"].erase("slip_margin");
  }
  return params;
}

json segment_parameters(json params, std::size_t segment) {
  params["segment"] = segment;
  return params;
}

}  // namespace

std::size_t Plan::add(Stage stage) {
  if (auto existing = find(stage.key)) {
    auto& placements = stages_[*existing].placements;
    placements.insert(placements.end(), stage.placements.begin(), stage.placements.end());
    return *existing;
  }
  const std::size_t index = stages_.size();
  for (const auto& input : stage.inputs) dependents_[index_.at(input)].push_back(index);
  index_.emplace(stage.key, index);
  stages_.push_back(std::move(stage));
  dependents_.emplace_back();
  return index;
}

std::optional<std::size_t> Plan::find(const std::string& key) const {
  const auto it = index_.find(key);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::size_t> Plan::input_indices(std::size_t index) const {
  std::vector<std::size_t> inputs;
  for (const auto& key : stages_[index].inputs) inputs.push_back(index_.at(key));
  return inputs;
}

std::size_t shear_segment_count(const json& config) {
  const double displacement = config.at("shear").at("displacement").get<double>();
  const double segment = config.at("shear").at("segment_displacement").get<double>();
  // A relative tolerance keeps 0.1 / 0.02 at five segments despite rounding.
  return static_cast<std::size_t>(std::ceil(displacement / segment * (1.0 - 1e-12)));
}

Plan build_plan(const experiment::Experiment& experiment, const std::string& physics_version) {
  Plan plan;
  std::vector<std::string> events_keys;
  auto make = [&](StageKind kind, json params, std::vector<std::string> inputs, int threads,
                  std::size_t run, std::string role) {
    Stage stage;
    stage.key = stage_key(kind, params, inputs, physics_version);
    stage.kind = kind;
    stage.params = std::move(params);
    stage.inputs = std::move(inputs);
    stage.threads = threads;
    stage.placements.push_back({run, std::move(role)});
    const std::string key = stage.key;
    plan.add(std::move(stage));
    return key;
  };
  for (std::size_t r = 0; r < experiment.runs.size(); ++r) {
    const json& c = experiment.runs[r].config;
    const int dem_threads = experiment.shear_threads;
    // Outputs and analysis of the run's own shear (a continued run's continuation).
    const json own = experiment::sheared_configuration(c);
    json analyze_params = {{"analysis_version", gsx::network::kAnalysisVersion}};
    if (own.at("outputs").at("vtk").get<bool>()) {
      analyze_params["vtk"] = {{"lx", c.at("box").at("lx")}, {"lz", c.at("box").at("lz")}};
    }
    std::vector<std::string> shear_keys;
    std::vector<std::string> analyze_keys;
    if (c.contains("import")) {
      // A run of another engine (cli/import_command.cpp): its files stand for the shear.
      shear_keys.push_back(make(StageKind::import, c.at("import"), {}, 1, r, "import"));
      analyze_keys.push_back(make(StageKind::analyze, analyze_params, {shear_keys.back()},
                                  experiment.analyze_threads, r, "analyze/0"));
    } else {
      // A continued run (experiment/continuation.hpp) builds its source's stages up to the state
      // it continues from, with its source's keys, under roles of its own ("source/shear/k": the
      // run_* views hold only its own segments); its own segments follow, and only they are
      // analysed and read by its events.
      const json source = experiment::source_configuration(c);
      const std::string pack =
          make(StageKind::pack, pick(source, layer::kPackingPaths), {}, dem_threads, r, "pack");
      std::string previous = make(StageKind::consolidate,
                                  pick(source, layer::kLoadingPaths, layer::kConsolidationPaths),
                                  {pack}, dem_threads, r, "consolidate");
      std::size_t first_own = 0;
      if (experiment::is_continued(c)) {
        first_own = experiment::shared_segment_count(c);
        const json params = shear_parameters(source);
        for (std::size_t k = 0; k < first_own; ++k) {
          previous = make(StageKind::shear, segment_parameters(params, k), {previous}, dem_threads,
                          r, "source/shear/" + std::to_string(k));
        }
      }
      const json params = shear_parameters(own);
      const std::size_t segments = shear_segment_count(own);
      for (std::size_t k = first_own; k < first_own + segments; ++k) {
        json segment = segment_parameters(params, k);
        // The continuation's first segment sets the new top plate mass (the checkpoint keeps it)
        // and perturbs the gouge.
        const json plates =
            first_own > 0 ? c.at("continuation").value("plates", json::object()) : json::object();
        if (k == first_own && plates.contains("mass")) {
          segment["plates"]["mass"] = plates.at("mass");
        }
        if (k == first_own && first_own > 0 && c.at("continuation").contains("perturbation")) {
          segment["perturbation"] = c.at("continuation").at("perturbation");
        }
        previous = make(StageKind::shear, std::move(segment), {previous}, dem_threads, r,
                        "shear/" + std::to_string(k));
        shear_keys.push_back(previous);
        analyze_keys.push_back(make(StageKind::analyze, analyze_params, {previous},
                                    experiment.analyze_threads, r, "analyze/" + std::to_string(k)));
      }
    }
    std::vector<std::string> events_inputs = shear_keys;
    events_inputs.insert(events_inputs.end(), analyze_keys.begin(), analyze_keys.end());
    // The snapshots' reach sets the smallest window b-bar's peak is sought in.
    constexpr std::array<std::string_view, 5> kEventsPaths{
        "analysis", "outputs.sample_interval", "outputs.snapshot_interval",
        "outputs.slip_snapshot_interval", "outputs.slip_margin"};
    json events_params = pick(own, kEventsPaths);
    // The events' statistics are part of the analysis (its version covers them).
    events_params["analysis_version"] = gsx::network::kAnalysisVersion;
    events_keys.push_back(make(StageKind::events, std::move(events_params),
                               std::move(events_inputs), 1, r, "events"));
  }
  json report_params = json::object();
  report_params["experiment"] = experiment.name;
  json labels = json::array();
  for (const auto& run : experiment.runs) labels.push_back(run.label);
  report_params["runs"] = std::move(labels);
  Stage report;
  report.kind = StageKind::report;
  report.key = stage_key(StageKind::report, report_params, events_keys, physics_version);
  report.params = std::move(report_params);
  report.inputs = std::move(events_keys);
  for (std::size_t r = 0; r < experiment.runs.size(); ++r)
    report.placements.push_back({r, "report"});
  plan.add(std::move(report));
  return plan;
}

}  // namespace gsx::dag

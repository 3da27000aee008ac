#pragma once
// The DAG of an experiment: pack -> consolidate -> shear segments -> analyze (one per segment, so
// analysis starts while the next segment runs) -> events -> report. Stages with the same key are
// one stage: a packing serves every run that shares its parameters.
#include <string>
#include <unordered_map>
#include <vector>

#include "dag/stage.hpp"
#include "experiment/experiment.hpp"

namespace gsx::dag {

class Plan {
 public:
  // Adds a stage or, when one with the same key exists, the new placement to it; returns its index.
  std::size_t add(Stage stage);

  // In dependency order: every stage after its inputs.
  const std::vector<Stage>& stages() const { return stages_; }
  const Stage& stage(std::size_t index) const { return stages_[index]; }
  std::size_t size() const { return stages_.size(); }
  std::optional<std::size_t> find(const std::string& key) const;
  // Indices of the stages that read stage `index`.
  const std::vector<std::size_t>& dependents(std::size_t index) const { return dependents_[index]; }
  std::vector<std::size_t> input_indices(std::size_t index) const;

 private:
  std::vector<Stage> stages_;
  std::vector<std::vector<std::size_t>> dependents_;
  std::unordered_map<std::string, std::size_t> index_;
};

// Number of shear segments a run is cut into.
std::size_t shear_segment_count(const nlohmann::json& config);

// Per run: pack, consolidate, shear segments, an analyze stage per segment, events; a report for
// the experiment. A run whose configuration has "import" (an imported run, cli/import_command.cpp)
// has one import stage in place of pack, consolidate and shear, and one analyze stage.
Plan build_plan(const experiment::Experiment& experiment, const std::string& physics_version);

}  // namespace gsx::dag

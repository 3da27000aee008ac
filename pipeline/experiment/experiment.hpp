#pragma once
// An experiment as gsx runs it: the validated, canonical document and its runs, one per point of
// sweep x series x protocols (DESIGN.md; issue 4, Experiments).
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiment/diagnostics.hpp"

namespace gsx::experiment {

struct RunSpec {
  std::string label;      // unique in the experiment, e.g. "sample=I protocol=constant_force"
  nlohmann::json config;  // the canonical configuration of this run (SI numbers, defaults filled)
  // Where each value this run varies came from: dotted path -> JSON pointer in the document.
  std::map<std::string, std::string> origins;
  // The parameters people filter on (the runs table's columns).
  std::optional<std::string> sample_label;
  std::string protocol;
  double confining_stress = 0.0;       // Pa
  std::optional<double> normal_force;  // N, constant_force only
  double shear_velocity = 0.0;         // m/s
  std::int64_t n_particles = 0;
  std::int64_t seed = 0;
};

// execution.slurm: how the slurm executor submits stages (docs/cluster.md).
struct SlurmSettings {
  std::string partition;  // empty: the cluster's default
  std::string account;
  std::string qos;
  std::map<std::string, double> time_limit_seconds;  // by stage kind; absent: the partition's
  double signal_before_limit_seconds = 300.0;
  std::vector<std::string> extra_args;  // more sbatch arguments, one element each
};

struct Experiment {
  std::string name;
  std::string source;        // file name, or "<embedded quickstart>"
  nlohmann::json canonical;  // the whole document, canonical (SI numbers, defaults filled in)
  std::string hash;          // SHA-256 of canonical.dump()
  int shear_threads = 1;
  int analyze_threads = 1;
  bool prune_snapshots = false;    // execution.prune_snapshots (exec/snapshot_pruning.hpp)
  std::string executor = "local";  // execution.executor: local or slurm
  SlurmSettings slurm;
  std::vector<RunSpec> runs;
  std::vector<Diagnostic> warnings;  // e.g. a run that may leave the quasi-static regime
};

// Parses, validates and expands; throws InvalidExperiment listing every problem found.
Experiment parse_experiment(const std::string& text, const std::string& source);
Experiment load_experiment_file(const std::filesystem::path& path);
Experiment load_quickstart_experiment();

// Why `name` cannot name an experiment (it must be one safe path component), if it cannot.
std::optional<std::string> name_problem(const std::string& name);

// The JSON pointer of a dotted configuration path in the base ("loading.x" -> "/base/loading/x").
std::string base_pointer(const std::string& dotted);
// Sets a dotted path inside a configuration object, creating objects on the way.
void set_dotted(nlohmann::json& config, const std::string& dotted, const nlohmann::json& value);
const nlohmann::json& get_dotted(const nlohmann::json& config, const std::string& dotted);

}  // namespace gsx::experiment

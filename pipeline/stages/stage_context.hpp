#pragma once
// What a stage kind sees while it runs in a worker process: its parameters, its inputs' stage
// directories, a place for checkpoints, a stop flag (SIGINT/SIGTERM) and a way to publish
// artifacts. A kind writes nothing outside its stage directory.
#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "dag/stage.hpp"
#include "stages/manifest.hpp"

namespace gsx::stages {

// The stage description the orchestrator writes to <stage dir>/stage.json before starting it:
// a dag::Stage without its placements, with the physics version its key was made with.
struct StageSpec {
  std::string key;
  dag::StageKind kind = dag::StageKind::pack;
  nlohmann::json params;
  std::vector<std::string> inputs;  // keys
  int threads = 1;
  std::string physics_version;
  nlohmann::json to_json() const;
  static StageSpec from_json(const nlohmann::json& document);
};

inline constexpr const char* kStageSpecFile = "stage.json";
inline constexpr const char* kProgressFile = "progress.json";

struct StageInput {
  StageSpec spec;
  std::filesystem::path directory;
};

// Thrown by a kind that stopped on request after saving what it needs to continue.
class StageInterrupted : public std::runtime_error {
 public:
  StageInterrupted() : std::runtime_error("stopped on request; resumes from its checkpoint") {}
};

class StageContext {
 public:
  StageContext(std::filesystem::path directory, StageSpec spec, std::vector<StageInput> inputs,
               const std::atomic<bool>& stop);

  const std::filesystem::path& directory() const { return directory_; }
  const StageSpec& spec() const { return spec_; }
  const nlohmann::json& params() const { return spec_.params; }
  const std::vector<StageInput>& inputs() const { return inputs_; }
  int threads() const { return spec_.threads; }
  bool stop_requested() const { return stop_.load(); }
  // <stage dir>/work/, for checkpoints and partial output; never an artifact.
  std::filesystem::path work_directory() const;

  // At most about once a second, writes progress.json (fraction done, message, elapsed time).
  void report_progress(double fraction, std::string_view message);

  // Writes an artifact atomically under the stage directory and records it for the manifest.
  void write_artifact(const std::string& name, std::string_view content);
  // Moves a finished file (e.g. written in work/) into place as an artifact.
  void publish_artifact(const std::filesystem::path& file, const std::string& name);
  // Declares that an artifact holds rows of a results table.
  void add_table(const std::string& table, const std::string& artifact);

  const std::vector<Artifact>& artifacts() const { return artifacts_; }
  const std::map<std::string, std::string>& tables() const { return tables_; }

 private:
  std::filesystem::path directory_;
  StageSpec spec_;
  std::vector<StageInput> inputs_;
  const std::atomic<bool>& stop_;
  std::vector<Artifact> artifacts_;
  std::map<std::string, std::string> tables_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_progress_{};
};

using StageFunction = std::function<void(StageContext&)>;

}  // namespace gsx::stages

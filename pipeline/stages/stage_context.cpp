#include "stages/stage_context.hpp"

#include "util/atomic_file.hpp"
#include "util/sha256.hpp"

namespace gsx::stages {

using nlohmann::json;

json StageSpec::to_json() const {
  return json{{"key", key},         {"kind", dag::kind_name(kind)},
              {"params", params},   {"inputs", inputs},
              {"threads", threads}, {"physics_version", physics_version}};
}

StageSpec StageSpec::from_json(const json& document) {
  StageSpec spec;
  spec.key = document.at("key").get<std::string>();
  const std::string kind = document.at("kind").get<std::string>();
  const auto parsed = dag::parse_kind(kind);
  if (!parsed) throw std::runtime_error("stage.json: no stage kind named " + kind);
  spec.kind = *parsed;
  spec.params = document.at("params");
  spec.inputs = document.at("inputs").get<std::vector<std::string>>();
  spec.threads = document.at("threads").get<int>();
  spec.physics_version = document.at("physics_version").get<std::string>();
  return spec;
}

StageContext::StageContext(std::filesystem::path directory, StageSpec spec,
                           std::vector<StageInput> inputs, const std::atomic<bool>& stop)
    : directory_(std::move(directory)),
      spec_(std::move(spec)),
      inputs_(std::move(inputs)),
      stop_(stop) {}

std::filesystem::path StageContext::work_directory() const {
  const auto path = directory_ / "work";
  std::filesystem::create_directories(path);
  return path;
}

void StageContext::report_progress(double fraction, std::string_view message) {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_progress_ < std::chrono::seconds(1) && fraction < 1.0) return;
  last_progress_ = now;
  const double elapsed = std::chrono::duration<double>(now - started_).count();
  const json progress{{"fraction", fraction}, {"message", message}, {"elapsed_seconds", elapsed}};
  util::write_file_atomically(directory_ / kProgressFile, progress.dump() + "\n");
}

void StageContext::write_artifact(const std::string& name, std::string_view content) {
  util::write_file_atomically(directory_ / name, content);
  artifacts_.push_back({name, util::sha256_hex(content), content.size()});
}

void StageContext::publish_artifact(const std::filesystem::path& file, const std::string& name) {
  const auto target = directory_ / name;
  std::filesystem::create_directories(target.parent_path());
  util::publish_file(file, target);
  artifacts_.push_back({name, util::sha256_file(target), std::filesystem::file_size(target)});
}

void StageContext::add_table(const std::string& table, const std::string& artifact) {
  tables_[table] = artifact;
}

}  // namespace gsx::stages

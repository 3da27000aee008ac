#include "stages/manifest.hpp"

#include <nlohmann/json.hpp>

#include "util/atomic_file.hpp"

namespace gsx::stages {

using nlohmann::json;

void write_manifest(const std::filesystem::path& stage_dir, const Manifest& manifest) {
  json artifacts = json::array();
  for (const auto& a : manifest.artifacts) {
    json artifact{{"path", a.path}, {"sha256", a.sha256}, {"bytes", a.bytes}};
    if (a.pruned) artifact["pruned"] = true;
    artifacts.push_back(std::move(artifact));
  }
  const json document{{"stage_key", manifest.stage_key},
                      {"kind", manifest.kind},
                      {"artifacts", artifacts},
                      {"tables", manifest.tables},
                      {"host", manifest.worker.host},
                      {"threads", manifest.worker.threads},
                      {"command_line", manifest.worker.command_line},
                      {"started_at", manifest.worker.started_at},
                      {"finished_at", manifest.worker.finished_at},
                      {"wall_seconds", manifest.worker.wall_seconds},
                      {"cpu_seconds", manifest.worker.cpu_seconds},
                      {"peak_memory_bytes", manifest.worker.peak_memory_bytes}};
  util::write_file_atomically(stage_dir / kManifestFile, document.dump(2) + "\n");
}

std::optional<Manifest> read_manifest(const std::filesystem::path& stage_dir) {
  return read_manifest_file(stage_dir / kManifestFile);
}

std::optional<Manifest> read_manifest_file(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    const json document = json::parse(util::read_text_file(path));
    Manifest manifest;
    manifest.stage_key = document.at("stage_key").get<std::string>();
    manifest.kind = document.at("kind").get<std::string>();
    for (const auto& a : document.at("artifacts")) {
      manifest.artifacts.push_back({a.at("path").get<std::string>(),
                                    a.at("sha256").get<std::string>(),
                                    a.at("bytes").get<std::uint64_t>(), a.value("pruned", false)});
    }
    manifest.tables = document.at("tables").get<std::map<std::string, std::string>>();
    WorkerReport& w = manifest.worker;
    w.host = document.at("host").get<std::string>();
    w.threads = document.at("threads").get<int>();
    w.command_line = document.at("command_line").get<std::string>();
    w.cpu_seconds = document.at("cpu_seconds").get<double>();
    w.peak_memory_bytes = document.at("peak_memory_bytes").get<std::int64_t>();
    w.started_at = document.at("started_at").get<std::string>();
    w.finished_at = document.at("finished_at").get<std::string>();
    w.wall_seconds = document.at("wall_seconds").get<double>();
    return manifest;
  } catch (const json::exception& e) {
    throw std::runtime_error("malformed manifest " + path.string() + ": " + e.what());
  }
}

}  // namespace gsx::stages

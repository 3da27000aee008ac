// import: a sheared layer run by LIGGGHTS (liggghts/dump_layer.hpp), from the copies of its dumps
// that `gsx import liggghts` keeps in the workdir (imports/<sha256>.dump), as the files of a
// shear segment: snapshots/*.tsv, time_series.tsv and segment.json, so that the analyze, events
// and report stages take it as they take gsx's own. params.atoms and params.contacts name each
// copy and its SHA-256 (the stage's key follows the files' contents); a copy that no longer has
// it is refused. import.json says where each snapshot came from.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include "layer/snapshot_file.hpp"
#include "layer/time_series.hpp"
#include "liggghts/dump_layer.hpp"
#include "stages/engine_stages.hpp"
#include "util/sha256.hpp"

namespace gsx::stages {
namespace {

using nlohmann::json;

// The workdir's copy of a dump, checked against the SHA-256 it was imported with. Stage
// directories are <workdir>/stages/<key> (exec/workdir.hpp).
std::filesystem::path imported_file(const StageContext& context, const json& file) {
  const auto path =
      context.directory().parent_path().parent_path() / file.at("file").get<std::string>();
  const std::string expected = file.at("sha256").get<std::string>();
  const std::string found = util::sha256_file(path);
  if (found != expected) {
    throw std::runtime_error(
        fmt::format("{} has SHA-256 {}, not the {} it was imported with: run the same gsx import "
                    "liggghts again, which copies it again from its source (the files named in "
                    "experiments.source)",
                    path.string(), found, expected));
  }
  return path;
}

}  // namespace

void run_import_stage(StageContext& context) {
  const json& p = context.params();
  const auto atoms_path = imported_file(context, p.at("atoms"));
  const auto contacts_path = imported_file(context, p.at("contacts"));
  std::filesystem::create_directories(context.directory() / "snapshots");
  std::string rows = layer::time_series_header();
  json names = json::array();
  json sources = json::array();
  const std::size_t count = liggghts::read_layer_run(
      atoms_path, contacts_path, p.at("compute_keywords").get<std::vector<std::string>>(),
      liggghts::dump_layer_options(p),
      [&](const liggghts::DumpLayerFrame& frame, std::size_t k, std::size_t frames) {
        if (context.stop_requested()) throw StageInterrupted();
        const std::string name = "snapshots/" + layer::snapshot_name(k);
        context.write_artifact(name, layer::format_snapshot(frame.snapshot));
        rows += liggghts::time_series_row(frame);
        names.push_back(name);
        sources.push_back({{"snapshot", k}, {"timestep", frame.snapshot.step}});
        context.report_progress(static_cast<double>(k + 1) / static_cast<double>(frames),
                                fmt::format("timestep {}", frame.snapshot.step));
      });
  context.write_artifact("time_series.tsv", rows);
  context.add_table("time_series", "time_series.tsv");
  const json segment{{"segment", 0},
                     {"first_snapshot", 0},
                     {"snapshot_count", count},
                     {"shear_start_time", 0.0},
                     {"snapshots", names}};
  context.write_artifact("segment.json", segment.dump(2) + "\n");
  const json provenance{{"engine", p.at("engine")},
                        {"atoms", p.at("atoms")},
                        {"contacts", p.at("contacts")},
                        {"timesteps", sources}};
  context.write_artifact("import.json", provenance.dump(2) + "\n");
  spdlog::info("{} timestep(s) of {} and {} imported", count, atoms_path.string(),
               contacts_path.string());
}

}  // namespace gsx::stages

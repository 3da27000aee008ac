#include "layer/layer_simulation.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <gsx/dem/layer.hpp>
#include <gsx/dem/world.hpp>
#include <nlohmann/json.hpp>

#include "layer/shear_run.hpp"
#include "layer/time_series.hpp"
#include "util/atomic_file.hpp"
#include "vtk/snapshot_vtk.hpp"
#include "vtk/vtk_polydata.hpp"

namespace gsx::layer {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool stop_requested(const LayerSimulationOptions& options) {
  return options.stop != nullptr && options.stop->load();
}

// Checks that `dir` may take this run; starts it (scene.json) if it holds none.
void claim_directory(const LayerScene& scene, const fs::path& dir,
                     const LayerSimulationOptions& options) {
  const fs::path scene_file = dir / "scene.json";
  if (!fs::exists(scene_file)) {
    if (fs::exists(dir) && !fs::is_empty(dir)) {
      throw LayerRunRefused(dir.string() +
                            " is not empty and holds no layer run; choose another "
                            "--out");
    }
    fs::create_directories(dir);
    util::write_file_atomically(scene_file, scene.document.dump(2) + "\n");
    return;
  }
  if (!options.resume) {
    throw LayerRunRefused(dir.string() +
                          " holds a layer run already; pass --resume to continue it, or choose "
                          "another --out");
  }
  json recorded;
  try {
    recorded = json::parse(util::read_text_file(scene_file));
  } catch (const json::parse_error& e) {
    throw LayerRunRefused("cannot resume: " + scene_file.string() + " is damaged (" + e.what() +
                          "); run again with another --out");
  }
  if (recorded != scene.document) {
    throw LayerRunRefused("cannot resume: " + scene_file.string() +
                          " differs from the scene given; resume with the same scene");
  }
}

// vtk/{particles,contacts,box}_<k>.vtp of every snapshot and snapshots.pvd, their time series
// (times since the start of shear).
void write_snapshot_vtk(const fs::path& dir, std::size_t snapshots, double time_origin,
                        const dem::LayerSpec& spec) {
  fs::create_directories(dir / "vtk");
  std::vector<vtk::CollectionEntry> entries;
  for (std::size_t k = 0; k < snapshots; ++k) {
    const SnapshotData snapshot = read_snapshot(dir / "snapshots" / snapshot_name(k));
    const double time = snapshot.time - time_origin;
    const vtk::SnapshotVtk files =
        vtk::snapshot_vtk(snapshot, time, vtk::layer_cell(snapshot, spec.length_x, spec.depth_z));
    int part = 0;
    for (const auto& [kind, text] : files.parts()) {
      const std::string name = fmt::format("vtk/{}_{:06}.vtp", kind, k);
      util::write_file_atomically(dir / name, *text);
      entries.push_back({time, part++, name});
    }
  }
  util::write_file_atomically(dir / "snapshots.pvd", vtk::format_collection(entries));
}

// Packs and consolidates into consolidated.ckpt and consolidation.tsv. A stop abandons it.
void consolidate(const LayerScene& scene, const fs::path& dir,
                 const LayerSimulationOptions& options, LayerSimulationSummary& summary) {
  const LayerConfig& c = scene.config;
  dem::ShearedLayer layer = dem::ShearedLayer::pack(c.spec, options.threads);
  spdlog::info("packed {} grains and {} plate grains; consolidating", c.spec.grain_count,
               layer.world().particles().size() - c.spec.grain_count);
  std::string rows = time_series_header();
  dem::LayerCallbacks callbacks;
  callbacks.on_sample = [&](const dem::LayerSample& s) { rows += time_series_row(s, 0.0); };
  callbacks.progress_interval = 2000;
  callbacks.on_progress = [&](std::uint64_t, double) {
    if (stop_requested(options)) throw ShearRunStopped();
  };
  const dem::ConsolidationResult result = layer.consolidate(c.load, c.consolidation, callbacks);
  const dem::LayerSample& f = result.final_state;
  spdlog::info(
      "consolidation {} after {} steps: h = {:.6g} m, porosity = {:.4f}, z = {:.3f}, "
      "sigma_n = {:.6g} Pa",
      result.reached ? "reached equilibrium" : "ran out of max_duration", result.steps, f.thickness,
      f.porosity, f.coordination, f.normal_stress);
  util::write_file_atomically(dir / "consolidation.tsv", rows);
  layer.save(dir / "consolidated.ckpt");
  summary.consolidated_now = true;
}

}  // namespace

LayerSimulationSummary simulate_layer(const LayerScene& scene, const fs::path& dir,
                                      const LayerSimulationOptions& options) {
  claim_directory(scene, dir, options);
  LayerSimulationSummary summary;
  if (fs::exists(dir / "summary.json")) {
    summary.already_complete = true;
    return summary;
  }
  if (!fs::exists(dir / "consolidated.ckpt")) consolidate(scene, dir, options, summary);

  const LayerConfig& c = scene.config;
  auto start = [&] {
    dem::ShearedLayer layer = dem::ShearedLayer::load(dir / "consolidated.ckpt", options.threads);
    layer.start_shear(c.shear);
    const std::uint64_t steps = layer.steps_for(c.displacement / c.shear.velocity);
    const double origin = layer.sample().time;
    return ShearStart{std::move(layer), steps, 0, origin, {}};
  };
  ShearRunControl control;
  control.threads = options.threads;
  control.stop_requested = [&] { return stop_requested(options); };
  const double segment_seconds = c.segment_displacement / c.shear.velocity;
  control.checkpoint_every_steps = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(segment_seconds / c.spec.timestep)));
  std::uint64_t reported_percent = 0;
  control.progress = [&](double fraction) {
    const auto percent = static_cast<std::uint64_t>(fraction * 100.0);
    if (percent / 10 > reported_percent / 10) spdlog::info("shear {}%", percent);
    reported_percent = percent;
  };
  ShearRunResult run = run_shear(dir, start, control, c.slip_sampling);

  run.layer.save(dir / "layer.ckpt");
  if (c.vtk) write_snapshot_vtk(dir, run.snapshot_count, run.time_origin, c.spec);
  remove_resume_point(dir);
  summary.resumed = run.resumed;
  summary.resumed_at = run.resumed_at;
  summary.shear_steps = run.steps;
  summary.final_state = run.layer.sample();
  summary.max_inertial_number = run.max_inertial_number;
  const double particle_steps = static_cast<double>(run.steps - run.resumed_at) *
                                static_cast<double>(run.layer.world().particles().size());
  if (particle_steps > 0) summary.ns_per_particle_step = run.seconds * 1e9 / particle_steps;
  const json done{{"shear_steps", run.steps},
                  {"snapshots", run.snapshot_count},
                  {"mu", summary.final_state.mu},
                  {"normal_stress", summary.final_state.normal_stress},
                  {"thickness", summary.final_state.thickness},
                  {"max_inertial_number", summary.max_inertial_number}};
  util::write_file_atomically(dir / "summary.json", done.dump(2) + "\n");
  return summary;
}

}  // namespace gsx::layer

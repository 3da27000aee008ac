#include "scene/layer_scene_run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <optional>

#include "gsx/dem/checkpoint_file.hpp"
#include "gsx/dem/world.hpp"
#include "scene/layer_scene_output.hpp"
#include "util/atomic_file.hpp"

namespace gsx::scene {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::size_t kCheckpointsKept = 2;

struct RunFiles {
  fs::path dir;
  fs::path scene() const { return dir / "scene.json"; }
  fs::path time_series() const { return dir / "timeseries.csv"; }
  fs::path snapshots() const { return dir / "snapshots"; }
  fs::path checkpoints() const { return dir / "checkpoints"; }
};

void say(const LayerRunOptions& options, const std::string& line) {
  if (options.log) options.log(line);
}

// The newest checkpoint that reads back; unreadable newer ones are reported and skipped.
std::optional<dem::ShearedLayer> newest_checkpoint(const RunFiles& files,
                                                   const LayerRunOptions& options) {
  for (const fs::path& path : checkpoints_newest_first(files.checkpoints())) {
    try {
      return dem::ShearedLayer::load(path, options.threads);
    } catch (const dem::CheckpointError& e) {
      say(options, fmt::format("warning: skipping {}: {}", path.string(), e.what()));
    }
  }
  return std::nullopt;
}

void start_fresh(const RunFiles& files, const json& document) {
  fs::create_directories(files.dir);
  fs::remove_all(files.snapshots());
  fs::remove_all(files.checkpoints());
  fs::create_directories(files.snapshots());
  fs::create_directories(files.checkpoints());
  util::write_file_atomically(files.scene(), document.dump(2) + "\n");
}

}  // namespace

LayerRunSummary run_layer_scene(const LoadedScene& loaded, const fs::path& directory,
                                const LayerRunOptions& options) {
  const LayerScene& scene = *loaded.layer;
  const RunFiles files{directory};
  const auto clock_start = std::chrono::steady_clock::now();
  LayerRunSummary summary;

  std::optional<dem::ShearedLayer> layer;
  if (fs::exists(files.scene())) {
    if (!options.resume) {
      throw LayerRunRefused(directory.string() +
                            " holds a layer run already; pass --resume to continue it, or "
                            "choose another --out");
    }
    if (json::parse(util::read_text_file(files.scene())) != loaded.document) {
      throw LayerRunRefused("cannot resume: " + files.scene().string() +
                            " differs from the scene given; resume with the same scene");
    }
    layer = newest_checkpoint(files, options);
  }
  if (layer) {
    summary.resumed = true;
    summary.resumed_from_step = layer->world().step_count();
    truncate_time_series(files.time_series(), summary.resumed_from_step);
    remove_snapshots_after(files.snapshots(), summary.resumed_from_step);
    say(options, fmt::format("resuming from step {}", summary.resumed_from_step));
  } else {
    if (options.resume && fs::exists(files.scene())) {
      say(options, "no checkpoint to resume from; starting again");
    }
    start_fresh(files, loaded.document);
  }

  TimeSeriesFile series(files.time_series(), summary.resumed);
  dem::LayerCallbacks callbacks;
  callbacks.on_sample = [&](const dem::LayerSample& row) { series.write(row); };
  callbacks.on_snapshot = [&](const dem::LayerSnapshot& s) {
    write_snapshot(files.snapshots(), s);
  };
  callbacks.on_regime_change = [&](const dem::RegimeChange& change) {
    say(options, change.quasi_static
                     ? fmt::format("back in the quasi-static regime at t = {:.6g} s (I = {:.3g})",
                                   change.time, change.inertial_number)
                     : fmt::format("warning: left the quasi-static regime at t = {:.6g} s: "
                                   "inertial number {:.3g} > {:g}",
                                   change.time, change.inertial_number, dem::kQuasiStaticLimit));
  };

  if (!layer) {
    layer.emplace(dem::ShearedLayer::pack(scene.spec, options.threads));
    say(options,
        fmt::format("packed {} grains and {} plate grains; consolidating", scene.spec.grain_count,
                    layer->world().particles().size() - scene.spec.grain_count));
    const dem::ConsolidationResult c =
        layer->consolidate(scene.load, scene.consolidation, callbacks);
    summary.consolidation_reached = c.reached;
    summary.consolidated = c.final_state;
    say(options, fmt::format("consolidation {} after {} steps: h = {:.6g} m, porosity = {:.4f}, "
                             "z = {:.3f}, sigma_n = {:.6g} Pa",
                             c.reached ? "reached equilibrium" : "ran out of max_duration", c.steps,
                             c.final_state.thickness, c.final_state.porosity,
                             c.final_state.coordination, c.final_state.normal_stress));
    layer->start_shear(scene.shear);
    series.write(layer->sample());
    series.sync();
    layer->save(checkpoint_path(files.checkpoints(), layer->world().step_count()));
  }

  const std::uint64_t end = layer->shear_start_step() + layer->steps_for(scene.shear_duration);
  const std::uint64_t segment =
      scene.checkpoint_every > 0 ? layer->steps_for(scene.checkpoint_every) : end;
  const auto shear_start = std::chrono::steady_clock::now();
  const std::uint64_t first = layer->world().step_count();
  while (layer->world().step_count() < end) {
    const std::uint64_t steps = std::min(segment, end - layer->world().step_count());
    layer->advance(steps, callbacks);
    series.sync();
    layer->save(checkpoint_path(files.checkpoints(), layer->world().step_count()));
    prune_checkpoints(files.checkpoints(), kCheckpointsKept);
    const dem::LayerSample now = layer->sample();
    say(options, fmt::format("shear {:5.1f}%  t = {:.6g} s  displacement = {:.4g} m  mu = {:.4f}",
                             100.0 * static_cast<double>(now.step - layer->shear_start_step()) /
                                 static_cast<double>(end - layer->shear_start_step()),
                             now.time, now.shear_displacement, now.mu));
  }
  const double shear_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - shear_start).count();
  summary.shear_steps = layer->world().step_count() - first;
  summary.final_state = layer->sample();
  summary.max_inertial_number = layer->max_inertial_number();
  summary.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  if (summary.shear_steps > 0) {
    summary.ns_per_particle_step = shear_seconds * 1e9 /
                                   (static_cast<double>(summary.shear_steps) *
                                    static_cast<double>(layer->world().particles().size()));
  }
  return summary;
}

}  // namespace gsx::scene

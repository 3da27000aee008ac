#include "layer/layer_scene.hpp"

#include <string_view>
#include <utility>

#include "experiment/experiment.hpp"

namespace gsx::layer {
namespace {

using experiment::Diagnostics;
using nlohmann::json;

struct Renamed {
  std::string_view key;
  std::string_view reason;
};

// Top-level keys of explicit scenes, and the layer keys of gsx's earlier layer-scene format.
constexpr Renamed kTopLevel[] = {
    {"materials",
     "a layer scene gives its material in /layer/material (youngs_modulus, "
     "poisson_ratio, density, restitution, friction)"},
    {"pairs", "a layer scene gives restitution and friction in /layer/material"},
    {"timestep", "moved to /layer/timestep"},
    {"skin", "moved to /layer/neighbour_skin"},
    {"duration", "a layer scene shears for /layer/shear/displacement (velocity x duration)"},
    {"output", "moved to /layer/outputs (sample_interval, snapshot_interval)"},
    {"particles", "not used by a layer scene, which generates its grains (/layer/particles)"},
    {"walls", "not used by a layer scene, which generates its plates and walls"},
    {"box", "not used by a layer scene; the layer's size is /layer/box"},
    {"gravity", "a layer scene has no gravity"},
};
constexpr Renamed kLayer[] = {
    {"grains",
     "renamed /layer/particles (count, diameter_min, diameter_max, "
     "loose_solid_fraction); the seed is /layer/seed"},
    {"size", "renamed /layer/box"},
    {"output",
     "renamed /layer/outputs: timeseries_every is sample_interval, snapshots_every is "
     "snapshot_interval, checkpoints_every is /layer/shear/segment_displacement (a "
     "checkpoint after each segment of shear displacement)"},
};

// Reports and removes the keys of other formats, so that the schema reports only the rest.
json without_other_formats(const json& document, Diagnostics& diagnostics) {
  for (const auto& [key, reason] : kTopLevel) {
    if (document.contains(std::string(key)))
      diagnostics.add("/" + std::string(key), std::string(reason));
  }
  for (const auto& [key, value] : document.items()) {
    if (key != "layer" && key != "description" && key != "$schema") {
      bool known = false;
      for (const auto& r : kTopLevel) known = known || r.key == key;
      if (!known)
        diagnostics.add("/" + key, "unknown key; a layer scene has description and layer");
    }
  }
  json layer = document["layer"];
  if (!layer.is_object()) return layer;
  for (const auto& [key, reason] : kLayer) {
    if (layer.contains(std::string(key))) {
      diagnostics.add("/layer/" + std::string(key), std::string(reason));
      layer.erase(std::string(key));
    }
  }
  if (layer.contains("material") && layer["material"].is_string()) {
    diagnostics.add("/layer/material",
                    "is the material itself now, not a name: {\"youngs_modulus\": ..., "
                    "\"poisson_ratio\": ..., \"density\": ..., \"restitution\": ..., "
                    "\"friction\": ...}");
    layer.erase("material");
  }
  if (layer.contains("shear") && layer["shear"].is_object() &&
      layer["shear"].contains("duration")) {
    diagnostics.add("/layer/shear/duration",
                    "replaced by /layer/shear/displacement (velocity x duration)");
    layer["shear"].erase("duration");
  }
  return layer;
}

// "/base/x" -> "/layer/x": the scene's layer is checked as the base of a one-run experiment.
std::string scene_path(const std::string& path) {
  constexpr std::string_view base = "/base";
  if (path.rfind(base, 0) == 0) return "/layer" + path.substr(base.size());
  return path;
}

}  // namespace

bool is_layer_scene(const json& document) {
  return document.is_object() && document.contains("layer");
}

LayerScene parse_layer_scene(const json& document, const std::string& source) {
  Diagnostics diagnostics;
  const json layer = without_other_formats(document, diagnostics);
  const json as_experiment{{"name", "layer_scene"}, {"base", layer}};
  experiment::Experiment e;
  try {
    e = experiment::parse_experiment(as_experiment.dump(), source);
  } catch (const experiment::InvalidExperiment& invalid) {
    for (const auto& d : invalid.diagnostics().items()) {
      diagnostics.add(scene_path(d.path), d.reason);
    }
  }
  if (!diagnostics.empty()) throw experiment::InvalidExperiment(source, std::move(diagnostics));
  LayerScene scene;
  scene.document = document;
  scene.configuration = std::move(e.runs.at(0).config);
  scene.config = layer_config(scene.configuration);
  for (const auto& w : e.warnings) scene.warnings.push_back({scene_path(w.path), w.reason});
  return scene;
}

}  // namespace gsx::layer

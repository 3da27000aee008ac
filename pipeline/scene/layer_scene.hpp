#pragma once
// The "layer" section of a scene (docs/layer.md): a generated sheared layer — packing, plates,
// loading, consolidation, shear and its outputs — run by `gsx simulate` instead of an explicit
// particle list. Materials, pairs, timestep and skin stay top-level keys, shared with explicit
// scenes; "layer" names one material, whose self-pair gives restitution and friction.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "gsx/dem/layer_params.hpp"
#include "scene/scene.hpp"

namespace gsx::scene {

struct LayerScene {
  std::string material;  // a key of "materials"
  dem::LayerSpec spec;   // material, restitution, friction, timestep, skin filled by resolve
  dem::LayerLoad load;
  dem::ConsolidationParams consolidation;
  dem::ShearParams shear;
  double shear_duration = 0;    // s
  double checkpoint_every = 0;  // s of shear between checkpoints; 0: only after consolidation
                                // and at the end
};

// The section parser for the key "layer"; it fills `out` and reports problems under "/layer".
SceneSection layer_section(LayerScene& out);

// Checks the layer against the rest of the scene (the material and its self-pair exist, a
// timestep is given, no explicit-scene keys that a layer does not use) and completes `layer`.
void resolve_layer(const Scene& scene, LayerScene& layer, Diagnostics& diagnostics);

// A scene file as `gsx simulate` reads it: explicit, or with a "layer" section.
struct LoadedScene {
  Scene scene;
  std::optional<LayerScene> layer;  // present when the file has a "layer" section
  nlohmann::json document;          // the file's JSON, as read
};

// Reads a scene file, explicit or layer. Throws InvalidScene listing every problem.
LoadedScene load_scene_file(const std::filesystem::path& path);

}  // namespace gsx::scene

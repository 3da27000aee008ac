#pragma once
// A `gsx simulate` layer scene (docs/layer.md): {"description": "...", "layer": {...}}, where
// "layer" is a run configuration of an experiment (experiments/experiment.schema.json,
// $defs/configuration): the same keys, units, defaults and checks as an experiment's "base", so a
// scene and an experiment describe a layer in one vocabulary.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiment/diagnostics.hpp"
#include "layer/layer_config.hpp"

namespace gsx::layer {

struct LayerScene {
  nlohmann::json document;       // the scene as given
  nlohmann::json configuration;  // "layer" in canonical form (SI numbers, defaults filled in)
  LayerConfig config;
  std::vector<experiment::Diagnostic> warnings;  // e.g. leaving the quasi-static regime
};

bool is_layer_scene(const nlohmann::json& document);

// Validates a layer scene document. Throws experiment::InvalidExperiment listing every problem
// with its JSON pointer (under /layer); a key of the earlier scene format gets its new spelling.
LayerScene parse_layer_scene(const nlohmann::json& document, const std::string& source);

}  // namespace gsx::layer

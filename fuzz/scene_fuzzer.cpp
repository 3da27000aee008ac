// The scene parsers of `gsx simulate` on arbitrary text, as simulate reads a file: user JSON, then
// the sheared-layer format or the explicit one. They must give a scene or a list of problems.
#include <cstddef>
#include <cstdint>
#include <string>

#include "experiment/experiment.hpp"
#include "layer/layer_scene.hpp"
#include "scene/scene.hpp"
#include "util/json_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  nlohmann::json document;
  try {
    document = gsx::util::parse_user_json(text);
  } catch (const gsx::util::JsonInputError&) {
    return 0;
  }
  try {
    if (gsx::layer::is_layer_scene(document)) {
      gsx::layer::parse_layer_scene(document, "fuzz.json");
    } else {
      gsx::scene::Diagnostics diagnostics;
      gsx::scene::parse_scene(document, diagnostics);
    }
  } catch (const gsx::experiment::InvalidExperiment&) {
    // The layer format's answer to bad input; the explicit one fills `diagnostics`.
  }
  return 0;
}

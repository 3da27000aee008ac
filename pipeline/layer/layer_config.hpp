#pragma once
// A sheared layer's configuration, typed. The JSON is the experiment's run configuration
// (experiments/experiment.schema.json, $defs/configuration) in canonical form: SI numbers,
// defaults filled in. This file is the one place where its keys become the engine's parameter
// structs (gsx/dem/layer_params.hpp): stage kinds call the function of their part with the
// subset of the configuration they declare (stages/stage_kinds.cpp), and `gsx simulate` layer
// scenes, which are a configuration too (docs/layer.md), call layer_config with all of it.
#include <array>
#include <gsx/dem/layer_params.hpp>
#include <nlohmann/json.hpp>
#include <string_view>

namespace gsx::layer {

// Each function reads the configuration paths listed above it, and no other: a stage's
// parameters are exactly these parts of its run's configuration (layer/configuration_paths.hpp
// picks them), so that changing any other value does not change the stage's key.
inline constexpr std::array<std::string_view, 7> kPackingPaths{
    "material", "particles", "box", "plates", "seed", "timestep", "neighbour_skin"};
dem::LayerSpec packing(const nlohmann::json& configuration);

inline constexpr std::array<std::string_view, 1> kLoadingPaths{"loading"};
dem::LayerLoad loading(const nlohmann::json& configuration);

// Consolidation rows are sampled at the shear's interval.
inline constexpr std::array<std::string_view, 2> kConsolidationPaths{"consolidation",
                                                                     "outputs.sample_interval"};
dem::ConsolidationParams consolidation(const nlohmann::json& configuration);

inline constexpr std::array<std::string_view, 3> kShearPaths{"shear.velocity",
                                                             "shear.drive_stiffness", "outputs"};
// Of kShearPaths' outputs, what the shear does not read: VTK files are the analyze stages'.
inline constexpr std::string_view kOutputsNotOfTheShear = "vtk";
dem::ShearParams shear(const nlohmann::json& configuration);

// Snapshots through slips (outputs.slip_snapshot_interval, slip_trigger_drop, slip_margin,
// slip_snapshots):
// read by the shear run driver (layer/slip_recorder.hpp), not the engine; part of kShearPaths'
// outputs.
struct SlipSampling {
  double interval = 0;       // s between the states offered to the recorder; 0: off
  double trigger_drop = 0;   // of mu, the recorder's detector hysteresis
  double margin = 0;         // s kept before each slip's peak and after its trough
  std::size_t per_slip = 0;  // states written per slip: between this and twice this
};
SlipSampling slip_sampling(const nlohmann::json& configuration);

struct LayerConfig {
  dem::LayerSpec spec;
  dem::LayerLoad load;
  dem::ConsolidationParams consolidation;
  dem::ShearParams shear;
  double displacement = 0;          // m, the whole shear (shear.displacement)
  double segment_displacement = 0;  // m, between checkpoints (shear.segment_displacement)
  SlipSampling slip_sampling;
  bool vtk = true;  // outputs.vtk: VTK files of the snapshots (vtk/snapshot_vtk.hpp)
};

LayerConfig layer_config(const nlohmann::json& configuration);

}  // namespace gsx::layer

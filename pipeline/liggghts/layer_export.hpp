#pragma once
// A gsx layer, consolidated or shearing, as a LIGGGHTS 3.8 run (`gsx export liggghts`,
// docs/formats.md): a data file of every particle and an input script of the same contact law,
// material, timestep, load and drive, so that a LIGGGHTS user can shear the same layer. Atom
// types: 1 gouge, 2 bottom plate grains (frozen), 3 top plate grains (one `fix rigid` body: moved
// at the shear velocity in x, free in y under the load with the plate's mass, held in z, not
// rotating), 4 the frictionless z walls. The script dumps
// the atoms and the contacts (compute pair/gran/local "id force delta") every snapshot interval
// in the form `gsx network` reads, and prints the gouge's force on the top plate for sigma and
// tau.
#include <cstdint>
#include <gsx/dem/layer.hpp>
#include <optional>
#include <string>

namespace gsx::liggghts {

struct LayerExport {
  std::string data;    // the LIGGGHTS data file (read_data)
  std::string script;  // the input script, reading "layer.data"
};

struct LayerExportOptions {
  double shear_velocity = 0;         // m/s of the top plate in x
  double snapshot_interval = 0;      // s between dumps
  double sample_interval = 0;        // s between thermo lines
  std::uint64_t steps = 0;           // of the run
  std::optional<double> plate_mass;  // kg; unset: the layer's top plate's
  std::string provenance;            // a line for the files' headers
};

LayerExport export_layer(const dem::ShearedLayer& layer, const LayerExportOptions& options);

}  // namespace gsx::liggghts

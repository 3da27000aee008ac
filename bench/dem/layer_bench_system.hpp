#pragma once
// The benchmark system: the paper's reference layer (7996 grains of 90-150 um, 11 x 1.5 x 0.8
// mm^3, Y = 65 GPa, dt = 15 ns, skin 20 um) consolidated under 500 kPa and sheared at 0.6 mm/s.
// Consolidating it takes about a minute, so the consolidated layer is cached as a checkpoint.
#include <filesystem>

#include "gsx/dem/layer.hpp"

namespace gsx::bench {

// The checkpoint path: $GSX_BENCH_LAYER, else layer_bench_7996.ckpt in the working directory.
std::filesystem::path bench_layer_checkpoint();

// Loads the cached consolidated layer, building and saving it first if it is missing, and starts
// the shear. Consolidation here is fast rather than thorough (compression at 5 m/s and a short
// settle): the benchmark needs a dense, loaded layer, not a converged one.
dem::ShearedLayer bench_layer(int threads);

}  // namespace gsx::bench

#include "layer_bench_system.hpp"

#include <cstdlib>
#include <iostream>

namespace gsx::bench {

std::filesystem::path bench_layer_checkpoint() {
  const char* path = std::getenv("GSX_BENCH_LAYER");
  return path != nullptr ? path : "layer_bench_7996.ckpt";
}

dem::ShearedLayer bench_layer(int threads) {
  const std::filesystem::path path = bench_layer_checkpoint();
  if (!std::filesystem::exists(path)) {
    std::cerr << "building the benchmark layer (once): " << path << "\n";
    dem::ShearedLayer layer = dem::ShearedLayer::pack(dem::LayerSpec{}, threads);
    dem::ConsolidationParams consolidation;
    consolidation.compression_speed = 5.0;
    consolidation.max_duration = 8e-4;
    const dem::ConsolidationResult result = layer.consolidate(dem::LayerLoad{}, consolidation);
    std::cerr << "  h = " << result.final_state.thickness
              << " m, porosity = " << result.final_state.porosity
              << ", z = " << result.final_state.coordination << "\n";
    layer.save(path);
  }
  dem::ShearedLayer layer = dem::ShearedLayer::load(path, threads);
  if (layer.phase() == dem::LayerPhase::kConsolidated) layer.start_shear(dem::ShearParams{});
  return layer;
}

}  // namespace gsx::bench

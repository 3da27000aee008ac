#pragma once
// The network analysis's version: raised by every change that alters its results for the same
// snapshot, even in the last bits. The pipeline puts it into the parameters of every analyze
// stage, so a workdir's measures from an older analysis are recomputed, never mixed with new
// ones, while its DEM stages keep their keys (gsx/dem/physics_version.hpp). Changes that keep
// every bit (speed, output, messages) leave it alone.
namespace gsx::network {

// 1: the first analysis. 2: per-source dependencies rounded at 2^(59 - bit_width(N)), not 62.
// 3: b-bar in parts and the coordination variants per snapshot (issue 23).
inline constexpr int kAnalysisVersion = 3;

}  // namespace gsx::network

#pragma once
// The physics version that enters every stage key: when the engine's results for the same
// parameters would change, this string changes and every stage re-runs. It includes the
// floating-point fingerprint of this build on this CPU, so that builds that could give other bits
// (another instruction set, another libm variant) never mix their results or continue each
// other's checkpoints: a mismatch re-runs (docs/cluster.md, "Mixing builds").
#include <string>

namespace gsx::stages {

std::string physics_version();

// "<instruction set the compiler may use for floating point>/<libm variant on this CPU>", e.g.
// "x86-64-fma-avx2/libm-fma" for a -march=native build on a recent x86, "x86-64-sse2/libm-fma"
// for the portable build there.
std::string floating_point_fingerprint();

}  // namespace gsx::stages

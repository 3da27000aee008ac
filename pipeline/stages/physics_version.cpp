#include "stages/physics_version.hpp"

#include <fmt/format.h>

#include <gsx/dem/checkpoint_file.hpp>
#include <gsx/dem/physics_version.hpp>

namespace gsx::stages {
namespace {

// What the compiler was allowed to emit: with FMA, a*b+c may be contracted into one rounding;
// wider vectors change nothing on their own without -ffast-math, but are named so that a build
// for another target is never assumed equal.
constexpr const char* compiled_instruction_set() {
#if defined(__x86_64__)
#if defined(__AVX512F__) && defined(__FMA__)
  return "x86-64-fma-avx512";
#elif defined(__AVX2__) && defined(__FMA__)
  return "x86-64-fma-avx2";
#elif defined(__FMA__)
  return "x86-64-fma";
#elif defined(__AVX__)
  return "x86-64-avx";
#else
  return "x86-64-sse2";
#endif
#elif defined(__aarch64__)
  return "aarch64";
#else
  return "other";
#endif
}

// glibc picks, when the program starts, FMA variants of exp, log, pow, sin, cos ... on CPUs with
// FMA and AVX2 (sysdeps/x86_64/fpu/multiarch); they may differ from the SSE2 ones in the last bit.
// The packing calls pow and log, so the same binary on two CPUs can start from other packings.
std::string libm_variant() {
#if defined(__x86_64__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("fma") && __builtin_cpu_supports("avx2")) return "libm-fma";
  if (__builtin_cpu_supports("fma4")) return "libm-fma4";
  return "libm-sse2";
#else
  return "libm";
#endif
}

}  // namespace

std::string floating_point_fingerprint() {
  return fmt::format("{}/{}", compiled_instruction_set(), libm_variant());
}

// The engine's physics version, its checkpoint format (a stage's checkpoints from another format
// cannot be continued) and the floating-point fingerprint. gsx's own version is left out: a
// release that changes no result must not recompute finished sweeps.
std::string physics_version() {
  return fmt::format("dem-physics-{}+checkpoint-{}+fp-{}", gsx::dem::kPhysicsVersion,
                     gsx::dem::kCheckpointFormatVersion, floating_point_fingerprint());
}

}  // namespace gsx::stages

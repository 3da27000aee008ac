#pragma once
// The packing generator's own pseudo-random numbers: xoshiro256** seeded through splitmix64.
// Fixed algorithms, so a seed gives the same packing on every compiler and standard library
// (std:: distributions are implementation-defined and differ between library versions).
#include <cstdint>

namespace gsx::dem {

class PackingRandom {
 public:
  explicit PackingRandom(std::uint64_t seed);

  // The next raw 64-bit output of xoshiro256**.
  std::uint64_t next();
  // Uniform in [0, 1), from the top 53 bits.
  double uniform();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::uint64_t s_[4];
};

}  // namespace gsx::dem

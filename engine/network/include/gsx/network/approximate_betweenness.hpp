#pragma once
// Approximate betweenness by source sampling (exact_betweenness stays the default).
//
// k distinct sources are drawn uniformly at random without replacement; each node's estimate is
// N/k times the sum of the sampled sources' dependencies, normalised as in betweenness.hpp, and
// is unbiased. Each sampled term lies in [0, N/(N-1)], so by Hoeffding's inequality (which holds
// for sampling without replacement, Hoeffding 1963, thm. 4) and a union bound over the N nodes,
//   P( max_n |b_est(n) - b(n)| >= eps ) <= delta   for   eps = N/(N-1) * sqrt(ln(2N/delta) / (2k)).
// The bound is absolute, on the normalised b, and loose for small b; with k = N it is exact.
#include <cstddef>
#include <cstdint>

#include "gsx/network/betweenness.hpp"

namespace gsx::network {

struct SamplingOptions {
  std::size_t sources = 256;  // k; clamped to N
  std::uint64_t seed = 1;
  BetweennessOptions betweenness{};
};

struct ApproximateBetweenness {
  Betweenness estimate;  // path_length_sum and reachable_pairs are scaled estimates too
  std::size_t sources = 0;
};

ApproximateBetweenness approximate_betweenness(const ContactGraph& graph,
                                               const SamplingOptions& options);

// eps of the bound above for N nodes, k sources and failure probability delta.
double sampling_error_bound(std::size_t nodes, std::size_t sources, double delta);

}  // namespace gsx::network

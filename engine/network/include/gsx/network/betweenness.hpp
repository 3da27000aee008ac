#pragma once
// Exact particle betweenness centrality b of the unweighted contact graph (paper eq. 9), over
// unordered pairs i != j != n, divided by (N-1)(N-2)/2 with N the number of nodes: networkx's
// betweenness_centrality(normalized=True). b lies in [0, 1]; the centre of a star scores 1;
// isolated nodes score 0; for N < 3 every b is 0.
//
// Bits do not depend on the thread count or on the order in which sources are processed: each
// source's dependencies are rounded once to a fixed binary point and summed in 128-bit integers.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gsx/network/contact_graph.hpp"

namespace gsx::network {

struct BetweennessOptions {
  int threads = 0;  // OpenMP threads; 0: OpenMP's default
};

struct Betweenness {
  std::vector<double> b{};  // per node, normalised as above
  // Sum of shortest-path lengths (hops) over ordered pairs of distinct, mutually reachable
  // nodes, and the number of such pairs: their ratio is the mean shortest-path length.
  std::uint64_t path_length_sum = 0;
  std::uint64_t reachable_pairs = 0;

  double mean_path_length() const;
};

Betweenness exact_betweenness(const ContactGraph& graph, const BetweennessOptions& options = {});

}  // namespace gsx::network

#pragma once
// Betweenness straight from its definition (paper eq. 9), for small graphs: all-pairs BFS
// distances and path counts, then b(v) = sum over unordered s < t (s, t != v) with
// d(s,v) + d(v,t) = d(s,t) of sigma_sv sigma_vt / sigma_st, divided by (N-1)(N-2)/2.
// Independent of Brandes' dependency recursion.
#include <limits>
#include <queue>
#include <vector>

#include "gsx/network/contact_graph.hpp"

namespace gsx::network::testing {

inline std::vector<double> brute_force_betweenness(const ContactGraph& g) {
  const std::size_t n = g.node_count();
  constexpr int kFar = std::numeric_limits<int>::max();
  std::vector<std::vector<int>> dist(n, std::vector<int>(n, kFar));
  std::vector<std::vector<double>> sigma(n, std::vector<double>(n, 0.0));
  for (NodeId s = 0; s < n; ++s) {
    std::queue<NodeId> queue;
    dist[s][s] = 0;
    sigma[s][s] = 1.0;
    queue.push(s);
    while (!queue.empty()) {
      const NodeId v = queue.front();
      queue.pop();
      for (NodeId w : g.neighbours(v)) {
        if (dist[s][w] == kFar) {
          dist[s][w] = dist[s][v] + 1;
          queue.push(w);
        }
        if (dist[s][w] == dist[s][v] + 1) sigma[s][w] += sigma[s][v];
      }
    }
  }
  std::vector<double> b(n, 0.0);
  if (n < 3) return b;
  const double pairs = static_cast<double>(n - 1) * static_cast<double>(n - 2) / 2.0;
  for (NodeId v = 0; v < n; ++v) {
    double sum = 0.0;
    for (NodeId s = 0; s < n; ++s)
      for (NodeId t = s + 1; t < n; ++t) {
        if (s == v || t == v || dist[s][t] == kFar || dist[s][v] == kFar || dist[v][t] == kFar)
          continue;
        if (dist[s][v] + dist[v][t] == dist[s][t]) sum += sigma[s][v] * sigma[v][t] / sigma[s][t];
      }
    b[v] = sum / pairs;
  }
  return b;
}

}  // namespace gsx::network::testing

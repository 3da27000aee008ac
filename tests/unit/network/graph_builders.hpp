#pragma once
// Small graphs with known betweenness, random graphs, and the fixture contact networks.
#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gsx/network/contact_graph.hpp"

namespace gsx::network::testing {

using Edges = std::vector<std::pair<NodeId, NodeId>>;

inline ContactGraph graph_of(std::size_t n, const Edges& edges) {
  return ContactGraph::from_edges(n, edges);
}

inline Edges path_edges(NodeId n, NodeId first = 0) {
  Edges e;
  for (NodeId v = first; v + 1 < first + n; ++v) e.emplace_back(v, v + 1);
  return e;
}

inline Edges cycle_edges(NodeId n) {
  Edges e = path_edges(n);
  e.emplace_back(n - 1, 0);
  return e;
}

inline Edges star_edges(NodeId n) {
  Edges e;
  for (NodeId v = 1; v < n; ++v) e.emplace_back(0, v);
  return e;
}

inline Edges complete_edges(NodeId n) {
  Edges e;
  for (NodeId u = 0; u < n; ++u)
    for (NodeId v = u + 1; v < n; ++v) e.emplace_back(u, v);
  return e;
}

inline Edges grid_edges(NodeId rows, NodeId cols) {
  Edges e;
  for (NodeId r = 0; r < rows; ++r)
    for (NodeId c = 0; c < cols; ++c) {
      const NodeId v = r * cols + c;
      if (c + 1 < cols) e.emplace_back(v, v + 1);
      if (r + 1 < rows) e.emplace_back(v, v + cols);
    }
  return e;
}

// Erdos-Renyi G(n, p), with a fixed seed.
inline Edges random_edges(NodeId n, double p, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Edges e;
  for (NodeId a = 0; a < n; ++a)
    for (NodeId b = a + 1; b < n; ++b)
      if (u(rng) < p) e.emplace_back(a, b);
  return e;
}

// A fixture contact list (header "i,j") with n nodes.
inline ContactGraph fixture_graph(const std::string& name, std::size_t n) {
  const std::string path = std::string(GSX_NETWORK_FIXTURES) + "/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  std::getline(in, line);
  Edges e;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    NodeId i = 0;
    NodeId j = 0;
    char comma = 0;
    if (fields >> i >> comma >> j) e.emplace_back(i, j);
  }
  return ContactGraph::from_edges(n, e);
}

}  // namespace gsx::network::testing

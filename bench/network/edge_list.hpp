#pragma once
// Reads an "i,j" contact list (the fixtures' format) into a ContactGraph with n nodes.
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gsx/network/contact_graph.hpp"

namespace gsx::network::bench {

inline ContactGraph read_edge_list(const std::string& path, std::size_t n) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  std::getline(in, line);
  std::vector<std::pair<NodeId, NodeId>> edges;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    NodeId i = 0;
    NodeId j = 0;
    char comma = 0;
    if (fields >> i >> comma >> j) edges.emplace_back(i, j);
  }
  return ContactGraph::from_edges(n, edges);
}

}  // namespace gsx::network::bench

#include "components.hpp"

#include <algorithm>
#include <vector>

namespace gsx::network::detail {

ComponentCount count_components(const ContactGraph& graph) {
  const std::size_t n = graph.node_count();
  std::vector<char> seen(n, 0);
  std::vector<NodeId> queue;
  queue.reserve(n);
  ComponentCount count;
  for (NodeId root = 0; root < n; ++root) {
    if (seen[root] != 0) continue;
    ++count.components;
    queue.assign(1, root);
    seen[root] = 1;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      for (const NodeId w : graph.neighbours(queue[head])) {
        if (seen[w] == 0) {
          seen[w] = 1;
          queue.push_back(w);
        }
      }
    }
    count.largest = std::max(count.largest, queue.size());
  }
  return count;
}

}  // namespace gsx::network::detail

#pragma once
// Connected components of the contact graph (isolated nodes are components of one).
#include <cstddef>

#include "gsx/network/contact_graph.hpp"

namespace gsx::network::detail {

struct ComponentCount {
  std::size_t components = 0;
  std::size_t largest = 0;
};

ComponentCount count_components(const ContactGraph& graph);

}  // namespace gsx::network::detail

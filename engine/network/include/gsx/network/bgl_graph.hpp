#pragma once
// The contact graph as a Boost Graph Library compressed_sparse_row_graph, for BGL's algorithms
// (the tests check exact_betweenness against brandes_betweenness_centrality on it). BGL's CSR
// graph is directed, so each contact appears as two arcs: BGL's Brandes then counts ordered
// pairs, and b = centrality / ((N-1)(N-2)).
#include <boost/graph/compressed_sparse_row_graph.hpp>

#include "gsx/network/contact_graph.hpp"

namespace gsx::network {

using BglGraph = boost::compressed_sparse_row_graph<boost::directedS>;

BglGraph to_bgl(const ContactGraph& graph);

}  // namespace gsx::network

#pragma once
// Coordination numbers that leave out what biases the plain z-bar (issue 23). The paper's z-bar
// is the plain mean over every gouge grain (SnapshotSummary::z_mean): contacts with the plates
// are not counted, which lowers it for grains next to a plate, and rattlers (grains with fewer
// than two contacts, which carry no load) count as grains. Each variant below removes one bias.
#include <cstdint>
#include <span>

#include "gsx/network/contact_graph.hpp"
#include "gsx/network/snapshot.hpp"

namespace gsx::network {

// The mechanical coordination number of Thornton (2000), (2C - N1) / (N - N0 - N1): rattlers
// (N0 grains without contacts, N1 with one) are left out together with the one contact end each
// z = 1 grain holds. 0 when every node is a rattler.
double non_rattler_coordination(const ContactGraph& graph);

// 2 x (gouge-gouge contacts with f_n > fraction x their mean f_n) / nodes: the contacts that
// carry load, without the short collisional ones a compaction adds. Needs the snapshot's forces.
double load_bearing_coordination(const Snapshot& snapshot, const ContactGraph& graph,
                                 double fraction = 0.1);

// Mean degree of the nodes whose flag is non-zero (one flag per node); 0 without such nodes.
double mean_degree(const ContactGraph& graph, std::span<const std::uint8_t> counted);

}  // namespace gsx::network

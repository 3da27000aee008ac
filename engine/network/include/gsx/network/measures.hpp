#pragma once
// Per-particle and per-snapshot measures of a contact network (paper, Method and Results).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gsx/network/betweenness.hpp"
#include "gsx/network/contact_graph.hpp"
#include "gsx/network/snapshot.hpp"

namespace gsx::network {

// Per node (gouge particle), indexed like ContactGraph nodes; particle ids via
// ContactGraph::particle_of_node().
struct ParticleMeasures {
  std::vector<double> b{};         // betweenness, normalised (betweenness.hpp)
  std::vector<std::uint32_t> z{};  // coordination: contacts with other gouge particles
  std::vector<double> pe{};        // potential energy (J); empty when the snapshot has no forces
};

// Thresholds of the complementary CDF of b (fig. 7b): 10^(-8 + k/10), k = 0..80, i.e. 1e-8..1.
std::vector<double> ccdf_grid();
// Fraction of values >= each threshold.
std::vector<double> ccdf(const std::vector<double>& values, const std::vector<double>& grid);

inline constexpr std::array<double, 5> kBQuantileLevels{0.1, 0.5, 0.9, 0.99, 0.999};

struct SnapshotSummary {
  std::size_t nodes = 0;
  std::size_t contacts = 0;  // gouge-gouge contacts (graph edges)
  double b_mean = 0.0;
  double b_max = 0.0;
  std::array<double, kBQuantileLevels.size()> b_quantiles{};  // at kBQuantileLevels
  double z_mean = 0.0;
  double rattler_fraction_z_below_2 = 0.0;  // nodes with z < 2
  double rattler_fraction_z0 = 0.0;         // isolated nodes
  std::size_t components = 0;               // connected components, isolated nodes included
  std::size_t largest_component = 0;        // nodes in the largest one
  // Mean hops over ordered pairs of distinct mutually reachable nodes; 0 without such pairs.
  double mean_path_length = 0.0;
  // b-bar in parts (issue 23). Every shortest path between a connected pair of nodes has
  // (hops - 1) interior nodes, so on a graph whose connected pairs all lie in its largest
  // component b_mean = connected_fraction x (mean_path_length - 1) / (N - 2) exactly, with
  //   connected_fraction = L(L-1) / (N(N-1)): the share of pairs the giant component connects
  //                        (rises when rattlers rejoin it, as in a compaction), and
  //   mean_path_length - 1: the paths' length (the paper's mechanism: lost contacts lengthen them);
  // in logs, ln b_mean = ln connected_fraction + ln(mean_path_length - 1) - ln(N - 2).
  // b_mean_giant = (mean_path_length - 1) / (L - 2) is the giant component's own b-bar.
  // L the largest component's nodes, N all nodes (rattlers included); both 0 when L < 3.
  double connected_fraction = 0.0;
  double b_mean_giant = 0.0;
  // Coordination without the plain z-bar's biases (coordination.hpp); z_load_bearing is 0
  // without forces.
  double z_non_rattler = 0.0;
  double z_load_bearing = 0.0;
  bool has_pe = false;
  double pe_total = 0.0;         // sum of pe over the gouge particles (J)
  std::vector<double> b_ccdf{};  // at ccdf_grid()
};

struct SnapshotAnalysis {
  ParticleMeasures particles;
  SnapshotSummary summary;
};

// Potential energy per node, as the paper and DESIGN.md define it: each contact holds
// F_n^2/k_n + F_t^2/k_t, shared evenly between its two particles; a particle's PE is the sum of
// its shares. Contacts with plate grains give the gouge particle its half. A contact with
// k_n <= 0 (or k_t <= 0 with F_t != 0) throws std::invalid_argument.
std::vector<double> potential_energy(const Snapshot& snapshot, const ContactGraph& graph);

// Summary and per-particle measures from a graph whose betweenness is already known (for
// example from IncrementalBetweenness).
SnapshotAnalysis summarize(const Snapshot& snapshot, const ContactGraph& graph,
                           const Betweenness& betweenness);

// Graph, exact betweenness and summary of one snapshot.
SnapshotAnalysis analyze_snapshot(const Snapshot& snapshot, const BetweennessOptions& options = {});

}  // namespace gsx::network

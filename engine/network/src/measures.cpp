#include "gsx/network/measures.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "components.hpp"
#include "gsx/network/coordination.hpp"
#include "sorted_quantile.hpp"

namespace gsx::network {

SnapshotAnalysis summarize(const Snapshot& snapshot, const ContactGraph& graph,
                           const Betweenness& betweenness) {
  const std::size_t n = graph.node_count();
  if (betweenness.b.size() != n) {
    throw std::invalid_argument("summarize: betweenness of another graph (" +
                                std::to_string(betweenness.b.size()) + " nodes, graph has " +
                                std::to_string(n) + ")");
  }
  SnapshotAnalysis analysis;
  ParticleMeasures& particles = analysis.particles;
  particles.b = betweenness.b;
  particles.z.resize(n);
  for (NodeId v = 0; v < n; ++v) particles.z[v] = graph.degree(v);
  particles.pe = potential_energy(snapshot, graph);

  SnapshotSummary& summary = analysis.summary;
  summary.nodes = n;
  summary.contacts = graph.edge_count();
  if (n > 0) {
    const double count = static_cast<double>(n);
    summary.b_mean = std::accumulate(particles.b.begin(), particles.b.end(), 0.0) / count;
    summary.z_mean = 2.0 * static_cast<double>(graph.edge_count()) / count;
    const auto below_2 = std::count_if(particles.z.begin(), particles.z.end(),
                                       [](std::uint32_t z) { return z < 2; });
    const auto isolated = std::count(particles.z.begin(), particles.z.end(), 0u);
    summary.rattler_fraction_z_below_2 = static_cast<double>(below_2) / count;
    summary.rattler_fraction_z0 = static_cast<double>(isolated) / count;
  }
  std::vector<double> sorted = particles.b;
  std::sort(sorted.begin(), sorted.end());
  summary.b_max = sorted.empty() ? 0.0 : sorted.back();
  for (std::size_t q = 0; q < kBQuantileLevels.size(); ++q)
    summary.b_quantiles[q] =
        sorted.empty() ? 0.0 : detail::sorted_quantile(sorted, kBQuantileLevels[q]);
  const detail::ComponentCount components = detail::count_components(graph);
  summary.components = components.components;
  summary.largest_component = components.largest;
  summary.mean_path_length = betweenness.mean_path_length();
  if (components.largest >= 3) {
    const auto pairs = [](std::size_t k) {
      return static_cast<double>(k) * static_cast<double>(k - 1);
    };
    summary.connected_fraction = pairs(components.largest) / pairs(n);
    summary.b_mean_giant =
        (summary.mean_path_length - 1.0) / static_cast<double>(components.largest - 2);
  }
  summary.z_non_rattler = non_rattler_coordination(graph);
  if (snapshot.has_forces()) summary.z_load_bearing = load_bearing_coordination(snapshot, graph);
  summary.has_pe = !particles.pe.empty();
  summary.pe_total = std::accumulate(particles.pe.begin(), particles.pe.end(), 0.0);
  summary.b_ccdf = ccdf(particles.b, ccdf_grid());
  return analysis;
}

SnapshotAnalysis analyze_snapshot(const Snapshot& snapshot, const BetweennessOptions& options) {
  const ContactGraph graph = ContactGraph::from_snapshot(snapshot);
  return summarize(snapshot, graph, exact_betweenness(graph, options));
}

}  // namespace gsx::network

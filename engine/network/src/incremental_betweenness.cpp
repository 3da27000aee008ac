#include "gsx/network/incremental_betweenness.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>
#include <vector>

#include "batched_brandes.hpp"
#include "fixed_point_totals.hpp"
#include "totals_to_betweenness.hpp"
#include "traversal_graph.hpp"

namespace gsx::network {
namespace {

using Edge = std::pair<NodeId, NodeId>;

// Contacts in one graph and not the other (u < v), from the sorted adjacency lists.
std::vector<Edge> changed_edges(const ContactGraph& before, const ContactGraph& after) {
  std::vector<Edge> changed;
  for (NodeId u = 0; u < before.node_count(); ++u) {
    const auto a = before.neighbours(u);
    const auto b = after.neighbours(u);
    std::size_t i = 0;
    std::size_t j = 0;
    while (i < a.size() || j < b.size()) {
      NodeId w = 0;
      if (j == b.size() || (i < a.size() && a[i] < b[j])) {
        w = a[i++];
      } else if (i == a.size() || b[j] < a[i]) {
        w = b[j++];
      } else {
        ++i;
        ++j;
        continue;
      }
      if (u < w) changed.emplace_back(u, w);
    }
  }
  return changed;
}

// Hops from source to every node (max() where unreachable).
void bfs_distances(const ContactGraph& g, NodeId source, std::vector<std::uint32_t>& dist,
                   std::vector<NodeId>& queue) {
  dist.assign(g.node_count(), std::numeric_limits<std::uint32_t>::max());
  queue.assign(1, source);
  dist[source] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const NodeId v = queue[head];
    for (const NodeId w : g.neighbours(v)) {
      if (dist[w] == std::numeric_limits<std::uint32_t>::max()) {
        dist[w] = dist[v] + 1;
        queue.push_back(w);
      }
    }
  }
}

// Internal ids (in `traversal`) of the given original nodes, sorted so batches stay compact.
std::vector<std::uint32_t> as_sources(const detail::TraversalGraph& traversal,
                                      const std::vector<NodeId>& nodes) {
  std::vector<std::uint32_t> sources;
  sources.reserve(nodes.size());
  for (const NodeId v : nodes) sources.push_back(traversal.internal_of[v]);
  std::sort(sources.begin(), sources.end());
  return sources;
}

}  // namespace

struct IncrementalBetweenness::State {
  IncrementalOptions options;
  std::optional<ContactGraph> graph;
  std::optional<detail::TraversalGraph> traversal;
  detail::FixedPointTotals totals;
  Betweenness result;
  UpdateStats stats;

  void from_scratch(const ContactGraph& next) {
    traversal.emplace(next);
    std::vector<std::uint32_t> sources(traversal->connected_nodes);
    std::iota(sources.begin(), sources.end(), 0u);
    totals = detail::sum_sources(*traversal, sources, 1, options.betweenness.threads);
    stats.from_scratch = true;
    stats.affected_sources = sources.size();
  }

  // Sources whose breadth-first levels in the old graph put the two ends of some changed
  // contact at different distances; none if more than `limit` (the caller then starts over).
  std::optional<std::vector<NodeId>> affected_sources(const std::vector<Edge>& changed,
                                                      std::size_t limit) const {
    const std::size_t n = graph->node_count();
    std::vector<char> affected(n, 0);
    std::size_t count = 0;
    std::vector<std::uint32_t> du;
    std::vector<std::uint32_t> dw;
    std::vector<NodeId> queue;
    for (const auto& [u, w] : changed) {
      // d(s, u) = d(u, s) in an undirected graph: two traversals cover all sources.
      bfs_distances(*graph, u, du, queue);
      bfs_distances(*graph, w, dw, queue);
      for (NodeId s = 0; s < n; ++s) {
        if (affected[s] == 0 && du[s] != dw[s]) {
          affected[s] = 1;
          if (++count > limit) return std::nullopt;
        }
      }
    }
    std::vector<NodeId> sources;
    sources.reserve(count);
    for (NodeId s = 0; s < n; ++s)
      if (affected[s] != 0) sources.push_back(s);
    return sources;
  }
};

IncrementalBetweenness::IncrementalBetweenness(IncrementalOptions options)
    : state_(std::make_unique<State>()) {
  state_->options = options;
}

IncrementalBetweenness::~IncrementalBetweenness() = default;
IncrementalBetweenness::IncrementalBetweenness(IncrementalBetweenness&&) noexcept = default;
IncrementalBetweenness& IncrementalBetweenness::operator=(IncrementalBetweenness&&) noexcept =
    default;

const UpdateStats& IncrementalBetweenness::last_update() const {
  return state_->stats;
}

const Betweenness& IncrementalBetweenness::update(const ContactGraph& next) {
  State& s = *state_;
  s.stats = UpdateStats{};
  if (!s.graph || s.graph->node_count() != next.node_count()) {
    s.from_scratch(next);
  } else {
    const std::vector<Edge> changed = changed_edges(*s.graph, next);
    s.stats.changed_contacts = changed.size();
    const auto limit = static_cast<std::size_t>(s.options.max_affected_fraction *
                                                static_cast<double>(next.node_count()));
    const auto affected = s.affected_sources(changed, limit);
    if (!affected) {
      s.from_scratch(next);
    } else {
      // Unaffected sources keep their contributions bit for bit (batched_brandes.hpp), so
      // replacing the affected ones' old contributions by their new ones is exact.
      detail::TraversalGraph after(next);
      const int threads = s.options.betweenness.threads;
      s.totals +=
          detail::sum_sources(*s.traversal, as_sources(*s.traversal, *affected), -1, threads);
      s.totals += detail::sum_sources(after, as_sources(after, *affected), 1, threads);
      s.traversal.emplace(std::move(after));
      s.stats.from_scratch = false;
      s.stats.affected_sources = affected->size();
    }
  }
  s.graph = next;
  s.result = detail::totals_to_betweenness(s.totals);
  return s.result;
}

}  // namespace gsx::network

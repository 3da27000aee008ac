// Exact betweenness of the fixture contact networks: gsx at 1 and 2 threads against BGL's
// brandes_betweenness_centrality. Usage: bench_network [google-benchmark flags]
// Environment: GSX_NETWORK_FIXTURES (default: the source tree's tests/fixtures/network),
// GSX_BENCH_LARGE=1 adds the 31984-node graph (BGL alone takes minutes there).
#include <benchmark/benchmark.h>

#include <boost/graph/betweenness_centrality.hpp>
#include <cstdlib>
#include <map>
#include <random>
#include <string>

#include "edge_list.hpp"
#include "gsx/network/betweenness.hpp"
#include "gsx/network/bgl_graph.hpp"
#include "gsx/network/incremental_betweenness.hpp"
#include "gsx/network/measures.hpp"

namespace {

using gsx::network::ContactGraph;

std::string fixture_dir() {
  const char* dir = std::getenv("GSX_NETWORK_FIXTURES");
  return dir != nullptr ? dir : GSX_NETWORK_FIXTURES;
}

const ContactGraph& fixture(std::size_t n) {
  static std::map<std::size_t, ContactGraph> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    const std::string path = fixture_dir() + "/slab_N" + std::to_string(n) + ".contacts.csv";
    it = cache.emplace(n, gsx::network::bench::read_edge_list(path, n)).first;
  }
  return it->second;
}

void gsx_exact(benchmark::State& state) {
  const ContactGraph& g = fixture(static_cast<std::size_t>(state.range(0)));
  const int threads = static_cast<int>(state.range(1));
  double mean = 0.0;
  for (auto _ : state) {
    const auto result = gsx::network::exact_betweenness(g, {.threads = threads});
    benchmark::DoNotOptimize(result.b.data());
    mean = 0.0;
    for (double b : result.b) mean += b;
    mean /= static_cast<double>(result.b.size());
  }
  state.counters["b_mean"] = mean;
}

void bgl_brandes(benchmark::State& state) {
  const ContactGraph& g = fixture(static_cast<std::size_t>(state.range(0)));
  const auto bgl = gsx::network::to_bgl(g);
  std::vector<double> centrality(g.node_count());
  for (auto _ : state) {
    boost::brandes_betweenness_centrality(
        bgl, boost::make_iterator_property_map(centrality.begin(), get(boost::vertex_index, bgl)));
    benchmark::DoNotOptimize(centrality.data());
  }
}

// One step of a sheared series: `changes` contacts open or close between nodes two hops apart,
// then IncrementalBetweenness updates b (recomputing affected sources, or all of them when too
// many are affected) and the snapshot summary is taken. Counters: affected sources per step and
// the fraction of steps that ran incrementally.
void gsx_series_step(benchmark::State& state) {
  const ContactGraph& start = fixture(static_cast<std::size_t>(state.range(0)));
  const auto changes = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  std::vector<std::pair<gsx::network::NodeId, gsx::network::NodeId>> edges;
  for (gsx::network::NodeId v = 0; v < start.node_count(); ++v)
    for (auto w : start.neighbours(v))
      if (v < w) edges.emplace_back(v, w);
  std::mt19937_64 rng(1);
  gsx::network::IncrementalBetweenness series({.betweenness = {.threads = threads}});
  ContactGraph graph = start;
  series.update(graph);
  double affected = 0.0;
  double incremental = 0.0;
  gsx::network::Snapshot empty{.particle_count = start.node_count()};
  for (auto _ : state) {
    state.PauseTiming();
    for (int k = 0; k < changes; ++k) {
      if (k % 2 == 0) {
        edges.erase(edges.begin() + static_cast<std::ptrdiff_t>(rng() % edges.size()));
      } else {
        const auto v = static_cast<gsx::network::NodeId>(rng() % graph.node_count());
        if (graph.degree(v) == 0) continue;
        const auto mid = graph.neighbours(v)[rng() % graph.degree(v)];
        const auto w = graph.neighbours(mid)[rng() % graph.degree(mid)];
        if (w != v) edges.emplace_back(v, w);
      }
    }
    graph = ContactGraph::from_edges(start.node_count(), edges);
    state.ResumeTiming();
    const auto& b = series.update(graph);
    benchmark::DoNotOptimize(gsx::network::summarize(empty, graph, b).summary.b_mean);
    affected += static_cast<double>(series.last_update().affected_sources);
    incremental += series.last_update().from_scratch ? 0.0 : 1.0;
  }
  state.counters["affected"] = benchmark::Counter(affected, benchmark::Counter::kAvgIterations);
  state.counters["incremental"] =
      benchmark::Counter(incremental, benchmark::Counter::kAvgIterations);
}

void register_all() {
  std::vector<std::int64_t> sizes{1999, 7996};
  if (const char* large = std::getenv("GSX_BENCH_LARGE"); large != nullptr && large[0] == '1')
    sizes.push_back(31984);
  for (std::int64_t n : sizes) {
    for (std::int64_t threads : {1, 2}) {
      benchmark::RegisterBenchmark("gsx_exact", gsx_exact)
          ->Args({n, threads})
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->MinTime(n > 10000 ? 0.1 : 1.0);
    }
    benchmark::RegisterBenchmark("bgl_brandes", bgl_brandes)
        ->Args({n})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MinTime(0.1);
  }
  for (std::int64_t changes : {2, 20}) {
    benchmark::RegisterBenchmark("gsx_series_step", gsx_series_step)
        ->Args({7996, changes, 2})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(5);
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

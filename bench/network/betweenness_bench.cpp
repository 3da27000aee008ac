// Exact betweenness of the fixture contact networks: gsx at 1 and 2 threads against BGL's
// brandes_betweenness_centrality. Usage: bench_network [google-benchmark flags]
// Environment: GSX_NETWORK_FIXTURES (default: the source tree's tests/fixtures/network),
// GSX_BENCH_LARGE=1 adds the 31984-node graph (BGL alone takes minutes there).
#include <benchmark/benchmark.h>

#include <boost/graph/betweenness_centrality.hpp>
#include <cstdlib>
#include <map>
#include <string>

#include "edge_list.hpp"
#include "gsx/network/betweenness.hpp"
#include "gsx/network/bgl_graph.hpp"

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
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// The time loop on the paper's sheared layer: nanoseconds per particle-step (all particles,
// plate grains included, as LIGGGHTS counts atoms) at 1 and 2 threads, and heap bytes per
// particle. Run beside LIGGGHTS with bench/liggghts/run.sh.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include "gsx/dem/world.hpp"
#include "layer_bench_system.hpp"

namespace {

constexpr std::uint64_t kStepsPerIteration = 100;

std::size_t heap_in_use() {
  return mallinfo2().uordblks;
}

void BM_ShearedLayerSteps(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const std::size_t heap_before = heap_in_use();
  gsx::dem::ShearedLayer layer = gsx::bench::bench_layer(threads);
  layer.advance(kStepsPerIteration);  // first neighbour list and caches
  const double bytes = static_cast<double>(heap_in_use() - heap_before);
  const double particles = static_cast<double>(layer.world().particles().size());
  for (auto _ : state) layer.advance(kStepsPerIteration);
  const double particle_steps = particles * static_cast<double>(kStepsPerIteration);
  state.counters["particles"] = particles;
  state.counters["threads"] = layer.world().threads();
  state.counters["bytes_per_particle"] = bytes / particles;
  state.counters["ns_per_particle_step"] =
      benchmark::Counter(particle_steps * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                    benchmark::Counter::kInvert);
  state.counters["contacts"] = static_cast<double>(layer.world().contact_history().size());
}

BENCHMARK(BM_ShearedLayerSteps)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();

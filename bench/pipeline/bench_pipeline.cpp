// bench_pipeline [--benchmark_filter=...]: the pipeline's own costs, without physics.
//   plan/10k      parse, validate and expand a sweep of 1200 runs, build its 10 001-stage DAG
//   status/10k    read and format `gsx status` of a workdir holding that DAG (half done)
//   ingest        time-series rows from a TSV into the store, in one transaction
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "dag/plan.hpp"
#include "exec/status_report.hpp"
#include "store/results_store.hpp"
#include "util/tsv.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// 400 seeds x 3 confining stresses = 1200 runs of 8 stages, 400 packings and one report.
std::string sweep_text() {
  json seeds = json::array();
  for (int s = 1; s <= 400; ++s) seeds.push_back(s);
  const json d{
      {"name", "bench"},
      {"base",
       {{"particles", {{"count", 300}}},
        {"box", {{"lx", "2 mm"}, {"ly", "0.5 mm"}, {"lz", "0.8 mm"}}},
        {"shear",
         {{"velocity", "6 mm/s"},
          {"displacement", "0.03 mm"},
          {"segment_displacement", "0.01 mm"}}},
        {"outputs", {{"sample_interval", "1 us"}, {"snapshot_interval", "0.5 ms"}}}}},
      {"sweep", {{"seed", seeds}, {"loading.confining_stress", {"1 MPa", "10 MPa", "100 MPa"}}}}};
  return d.dump();
}

void plan_10k(benchmark::State& state) {
  const std::string text = sweep_text();
  std::size_t stages = 0;
  for (auto _ : state) {
    const auto experiment = gsx::experiment::parse_experiment(text, "bench.json");
    const auto plan = gsx::dag::build_plan(experiment, "bench");
    stages = plan.size();
    benchmark::DoNotOptimize(stages);
  }
  state.counters["stages"] = static_cast<double>(stages);
}
BENCHMARK(plan_10k)->Unit(benchmark::kMillisecond);

fs::path status_workdir() {
  static const fs::path root = [] {
    const fs::path dir =
        fs::temp_directory_path() / ("gsx_bench_status_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const auto experiment = gsx::experiment::parse_experiment(sweep_text(), "bench.json");
    const auto plan = gsx::dag::build_plan(experiment, "bench");
    auto store = gsx::store::ResultsStore::open_for_writing(dir / "gsx.sqlite");
    const auto runs = store.record_runs(store.record_experiment(experiment, "t0"), experiment);
    store.record_plan(plan, runs, "bench", "stages");
    store.database().execute("UPDATE stages SET status = 'done' WHERE rowid % 2 = 0");
    return dir;
  }();
  return root;
}

void status_10k(benchmark::State& state) {
  const gsx::exec::Workdir workdir{status_workdir()};
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = gsx::exec::format_status(gsx::exec::read_status(workdir, ""), false);
    bytes = text.size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["output_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(status_10k)->Unit(benchmark::kMillisecond);

void ingest_time_series(benchmark::State& state) {
  const auto rows = static_cast<std::size_t>(state.range(0));
  const fs::path dir =
      fs::temp_directory_path() / ("gsx_bench_ingest_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "ts.tsv");
    out << gsx::util::tsv_line({"step", "time", "shear_displacement", "mu", "normal_stress",
                                "shear_stress", "thickness", "porosity", "z_mean", "kinetic_energy",
                                "inertial_number"});
    for (std::size_t i = 0; i < rows; ++i) {
      const double t = 1.5e-6 * static_cast<double>(i);
      using gsx::util::tsv_number;
      out << gsx::util::tsv_line({std::to_string(i), tsv_number(t), tsv_number(6e-3 * t),
                                  tsv_number(0.4 + 1e-3 * std::sin(t * 1e4)), "500000.123",
                                  tsv_number(2e5 + std::cos(t)), "0.00150123456789",
                                  "0.41234567891234", "4.5123456789", "1.2345678901e-12",
                                  "1.23456789e-05"});
    }
  }
  auto store = gsx::store::ResultsStore::open_for_writing(dir / "gsx.sqlite");
  int iteration = 0;
  auto stage = store.database().prepare(
      "INSERT INTO stages (stage_key, kind, params_json, physics_version, threads, status) "
      "VALUES (?, 'shear', '{}', 'bench', 1, 'running')");
  for (auto _ : state) {
    const std::string key = "stage" + std::to_string(iteration++);
    stage.bind(1, key);
    stage.run();
    gsx::store::Transaction transaction(store.database());
    benchmark::DoNotOptimize(
        gsx::store::ingest_table_rows(store.database(), "time_series", key, dir / "ts.tsv"));
    transaction.commit();
  }
  state.counters["rows_per_second"] =
      benchmark::Counter(static_cast<double>(rows) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  fs::remove_all(dir);
}
BENCHMARK(ingest_time_series)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

# Pipeline benchmarks: planning a 10 000-stage sweep (goal < 1 s), `gsx status` on it (goal
# < 0.5 s), ingesting time-series rows (goal >= 1e5 rows/s).
add_executable(bench_pipeline bench_pipeline.cpp)
target_link_libraries(bench_pipeline PRIVATE gsx_pipeline benchmark::benchmark gsx_compiler_policy)

# Network benchmarks: Google Benchmark (gsx vs BGL) and compare.py (gsx, BGL, igraph, networkx).
add_executable(bench_network betweenness_bench.cpp)
target_link_libraries(bench_network PRIVATE gsx_network benchmark::benchmark gsx_compiler_policy)
target_compile_definitions(bench_network
                           PRIVATE GSX_NETWORK_FIXTURES="${PROJECT_SOURCE_DIR}/tests/fixtures/network")

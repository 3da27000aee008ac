# DEM benchmarks: the time loop of the paper's sheared layer (~8000 grains + two plates, paper's
# material and timestep), and the tool that hands the same system to LIGGGHTS (bench/liggghts).
add_library(gsx_bench_layer_system STATIC layer_bench_system.cpp)
target_include_directories(gsx_bench_layer_system PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gsx_bench_layer_system PUBLIC gsx_dem PRIVATE gsx_compiler_policy)

add_executable(dem_layer_bench layer_bench.cpp)
target_link_libraries(dem_layer_bench PRIVATE gsx_bench_layer_system benchmark::benchmark
                      gsx_compiler_policy)

add_executable(dem_layer_to_liggghts layer_to_liggghts.cpp)
target_link_libraries(dem_layer_to_liggghts PRIVATE gsx_bench_layer_system gsx_compiler_policy)

# Integration tests: whole `gsx run`s into temporary workdirs. gsx_synthetic is the gsx command
# line with test-double stage kinds (no physics) so that executor, resume and store tests take
# seconds; engine_run_test runs the real gsx on a tiny layer.
add_executable(gsx_synthetic synthetic_gsx_main.cpp synthetic_stages.cpp)
target_include_directories(gsx_synthetic PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gsx_synthetic PRIVATE gsx_pipeline gsx_compiler_policy)

add_executable(test_pipeline_integration executor_test.cpp gsx_process.cpp)
target_link_libraries(test_pipeline_integration PRIVATE gsx_pipeline GTest::gtest_main
                      gsx_compiler_policy)
target_compile_definitions(test_pipeline_integration PRIVATE
  GSX_SYNTHETIC_BINARY="$<TARGET_FILE:gsx_synthetic>")
add_dependencies(test_pipeline_integration gsx_synthetic)
gtest_discover_tests(test_pipeline_integration PROPERTIES LABELS integration)

add_executable(test_pipeline_engine_run engine_run_test.cpp gsx_process.cpp)
target_link_libraries(test_pipeline_engine_run PRIVATE gsx_pipeline GTest::gtest_main
                      gsx_compiler_policy)
target_compile_definitions(test_pipeline_engine_run PRIVATE GSX_BINARY="$<TARGET_FILE:gsx>"
  GSX_QUERIES_DIR="${PROJECT_SOURCE_DIR}/results_schema/queries")
add_dependencies(test_pipeline_engine_run gsx)
gtest_discover_tests(test_pipeline_engine_run PROPERTIES LABELS integration)

add_executable(test_pipeline_hostile_input hostile_input_test.cpp gsx_process.cpp)
target_link_libraries(test_pipeline_hostile_input PRIVATE gsx_pipeline GTest::gtest_main
                      gsx_compiler_policy)
target_compile_definitions(test_pipeline_hostile_input PRIVATE GSX_BINARY="$<TARGET_FILE:gsx>"
  GSX_BAD_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad_scenes"
  GSX_SCENES_DIR="${PROJECT_SOURCE_DIR}/experiments/scenes"
  GSX_EXPERIMENTS_DIR="${PROJECT_SOURCE_DIR}/experiments")
add_dependencies(test_pipeline_hostile_input gsx)
gtest_discover_tests(test_pipeline_hostile_input PROPERTIES LABELS integration)

# Against a real SLURM (scripts/slurm-local.sh): one test at a time, the cluster is shared. The
# time-limit test takes minutes and the real layer's runs the engine twice: "slow", left out of
# the sanitizer run. (One label
# each: a list such as "integration;slurm" does not survive gtest_discover_tests' PROPERTIES.)
add_executable(test_pipeline_slurm slurm_test.cpp gsx_process.cpp)
target_link_libraries(test_pipeline_slurm PRIVATE gsx_pipeline GTest::gtest_main
                      gsx_compiler_policy)
target_compile_definitions(test_pipeline_slurm PRIVATE
  GSX_SYNTHETIC_BINARY="$<TARGET_FILE:gsx_synthetic>" GSX_BINARY="$<TARGET_FILE:gsx>"
  GSX_TINY_LAYER="${CMAKE_CURRENT_SOURCE_DIR}/tiny_layer.json")
add_dependencies(test_pipeline_slurm gsx_synthetic gsx)
gtest_discover_tests(test_pipeline_slurm TEST_FILTER "-*TimeLimit*:*RealLayer*"
                     PROPERTIES LABELS slurm RESOURCE_LOCK slurm)
gtest_discover_tests(test_pipeline_slurm TEST_FILTER "*TimeLimit*:*RealLayer*"
                     PROPERTIES LABELS slow RESOURCE_LOCK slurm
                     TIMEOUT 900)

# Workdirs on a disk that fills up and on a read-only mount: the tests mount tmpfs and bind mounts
# (root; skipped without the right, failed with GSX_REQUIRE_MOUNTS=1).
add_executable(test_pipeline_media media_test.cpp gsx_process.cpp)
target_link_libraries(test_pipeline_media PRIVATE gsx_pipeline GTest::gtest_main
                      gsx_compiler_policy)
target_compile_definitions(test_pipeline_media PRIVATE
  GSX_SYNTHETIC_BINARY="$<TARGET_FILE:gsx_synthetic>")
add_dependencies(test_pipeline_media gsx_synthetic)
gtest_discover_tests(test_pipeline_media PROPERTIES LABELS integration)

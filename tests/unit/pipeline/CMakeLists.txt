# Unit tests of gsx_pipeline: SHA-256, units, validation (a corpus of bad experiments with their
# expected messages), expansion, keys, DAG, store, workdir lock, manifests, scenes (explicit and
# layer), the layer's configuration mapping, its run driver, slip recorder and file formats.
add_executable(test_pipeline_unit
  sha256_test.cpp units_test.cpp validation_test.cpp bad_experiments_test.cpp expansion_test.cpp
  stage_key_test.cpp plan_test.cpp store_test.cpp workdir_lock_test.cpp manifest_test.cpp
  json_diff_test.cpp chart_test.cpp test_experiments.cpp scene_parse_test.cpp
  layer_config_test.cpp layer_scene_test.cpp layer_files_test.cpp dem_stages_test.cpp
  slip_statistics_test.cpp claims_statistics_test.cpp slip_recorder_test.cpp report_test.cpp json_input_test.cpp
  executor_parts_test.cpp scene_checks_test.cpp vtk_polydata_test.cpp liggghts_dump_test.cpp
  dump_layer_test.cpp snapshot_pruning_test.cpp artifact_check_test.cpp)
target_link_libraries(test_pipeline_unit PRIVATE gsx_pipeline GTest::gtest_main gsx_compiler_policy)
target_compile_definitions(test_pipeline_unit PRIVATE
  GSX_BAD_EXPERIMENTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad_experiments"
  GSX_EXPERIMENTS_DIR="${PROJECT_SOURCE_DIR}/experiments")
gtest_discover_tests(test_pipeline_unit PROPERTIES LABELS unit)

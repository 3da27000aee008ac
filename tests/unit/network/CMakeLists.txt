# Unit tests of gsx_network (engine) and of `gsx network` (pipeline/network_io, the CLI).
set(GSX_NETWORK_FIXTURES ${PROJECT_SOURCE_DIR}/tests/fixtures/network)

function(gsx_network_test name)
  cmake_parse_arguments(ARG "" "LABELS" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main gsx_compiler_policy)
  target_compile_definitions(${name} PRIVATE GSX_NETWORK_FIXTURES="${GSX_NETWORK_FIXTURES}")
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

gsx_network_test(test_network_engine LABELS unit
  SOURCES contact_graph_test.cpp betweenness_small_graphs_test.cpp
          betweenness_random_graphs_test.cpp betweenness_fixture_test.cpp
          incremental_betweenness_test.cpp approximate_betweenness_test.cpp measures_test.cpp
          slip_events_test.cpp event_response_test.cpp resampling_test.cpp
          epoch_statistics_test.cpp stick_trend_test.cpp precursor_skill_test.cpp
          logistic_gain_test.cpp
  LIBS gsx_network)

# The CSV reader and the command live in gsx_pipeline.
gsx_network_test(test_network_cli LABELS unit SOURCES network_cli_test.cpp LIBS gsx_pipeline)

# One label only: gtest_discover_tests does not pass a list of labels through intact.
gsx_network_test(test_network_engine_slow LABELS slow
  SOURCES betweenness_fixture_large_test.cpp LIBS gsx_network)

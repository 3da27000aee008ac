# Unit tests of gsx_dem. Every *_test.cpp here is one test program linking gsx_dem only; they may
# include the engine's private headers (engine/dem/src) to test its parts directly.
file(GLOB GSX_DEM_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${GSX_DEM_UNIT_TESTS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(dem_${name} ${source})
  target_link_libraries(dem_${name} PRIVATE gsx_dem GTest::gtest_main gsx_compiler_policy)
  target_include_directories(dem_${name} PRIVATE ${PROJECT_SOURCE_DIR}/engine/dem/src)
  gtest_discover_tests(dem_${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endforeach()

# Unit tests of gsx_dem (and of the scene parser in pipeline/scene). Every *_test.cpp here is one
# test program; files whose names start with "scene_" link gsx_pipeline, the others gsx_dem only.
# They may include the engine's private headers (engine/dem/src) to test its parts directly.
file(GLOB GSX_DEM_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${GSX_DEM_UNIT_TESTS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(dem_${name} ${source})
  if(name MATCHES "^(scene_|layer_scene_)")
    target_link_libraries(dem_${name} PRIVATE gsx_pipeline GTest::gtest_main gsx_compiler_policy)
  else()
    target_link_libraries(dem_${name} PRIVATE gsx_dem GTest::gtest_main gsx_compiler_policy)
  endif()
  target_include_directories(dem_${name} PRIVATE ${PROJECT_SOURCE_DIR}/engine/dem/src)
  gtest_discover_tests(dem_${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endforeach()

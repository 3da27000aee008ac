# Physics verification against analytical solutions, with stated tolerances (label "physics").
# Every *_test.cpp is one program. A test whose name contains "Slow" (e.g. TEST(ImpactSlow, ...))
# gets the label "slow" instead, which the sanitizer build skips. (One label each: a list such as
# "physics;slow" does not survive gtest_discover_tests' PROPERTIES and would be lost.)
file(GLOB GSX_PHYSICS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${GSX_PHYSICS_TESTS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(physics_${name} ${source})
  target_link_libraries(physics_${name} PRIVATE gsx_dem GTest::gtest_main gsx_compiler_policy)
  gtest_discover_tests(physics_${name} TEST_FILTER "-*Slow*" PROPERTIES LABELS physics
                       DISCOVERY_TIMEOUT 60)
  gtest_discover_tests(physics_${name} TEST_FILTER "*Slow*" TEST_SUFFIX ".slow"
                       PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)
endforeach()

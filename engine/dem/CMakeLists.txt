# gsx_dem: the DEM engine (Eigen, OpenMP). Knows nothing of JSON, SQLite or the workdir.
file(GLOB GSX_DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gsx_dem STATIC ${GSX_DEM_SOURCES})
target_include_directories(gsx_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gsx_dem PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE gsx_compiler_policy)
# The contact loop's square roots vectorise only when they need not set errno (contact_batch.hpp);
# nothing in the engine reads errno.
target_compile_options(gsx_dem PRIVATE -fno-math-errno)

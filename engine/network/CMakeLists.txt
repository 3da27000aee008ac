# gsx_network: contact-network analysis (BGL, OpenMP). Reads its own plain snapshot type.
file(GLOB GSX_NETWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gsx_network STATIC ${GSX_NETWORK_SOURCES})
target_include_directories(gsx_network PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gsx_network PUBLIC Boost::headers OpenMP::OpenMP_CXX PRIVATE gsx_compiler_policy)
# The batched traversal's lane vectors (src/batched_brandes.hpp) are returned by value from
# inline helpers; GCC notes that 64-byte vectors change the ABI without AVX-512. They never cross
# a translation unit or library boundary, so the note does not apply.
target_compile_options(gsx_network PRIVATE -Wno-psabi)

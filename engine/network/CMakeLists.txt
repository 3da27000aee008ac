# gsx_network: contact-network analysis (BGL, OpenMP). Reads its own plain snapshot type.
file(GLOB GSX_NETWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gsx_network STATIC ${GSX_NETWORK_SOURCES})
target_include_directories(gsx_network PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gsx_network PUBLIC Boost::headers OpenMP::OpenMP_CXX PRIVATE gsx_compiler_policy)

# gsx_pipeline: the workflow library; gsx: the command line. Sources are globbed per folder
# (cli/, experiment/, dag/, store/, exec/, scene/, report/ ...) so that each part can add files.
file(GLOB_RECURSE GSX_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER GSX_PIPELINE_SOURCES EXCLUDE REGEX "/cli/main\\.cpp$")
add_library(gsx_pipeline STATIC ${GSX_PIPELINE_SOURCES})
target_include_directories(gsx_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gsx_pipeline PUBLIC JSON_DIAGNOSTICS=1
                           GSX_VERSION="${PROJECT_VERSION}")
target_link_libraries(gsx_pipeline PUBLIC gsx_dem gsx_network nlohmann_json::nlohmann_json
                      SQLite::SQLite3 spdlog::spdlog fmt::fmt CLI11::CLI11 Threads::Threads
                      PRIVATE gsx_compiler_policy)

add_executable(gsx cli/main.cpp)
target_link_libraries(gsx PRIVATE gsx_pipeline gsx_compiler_policy)

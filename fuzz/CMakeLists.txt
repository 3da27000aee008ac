# libFuzzer targets for what gsx reads from users: experiments, scenes, contact files. Each
# <name>_fuzzer.cpp is one program; fuzz/corpus/<name>/ is its seed corpus (scripts/fuzz.sh).
file(GLOB GSX_FUZZERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzzer.cpp)
foreach(source ${GSX_FUZZERS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE gsx_pipeline gsx_compiler_policy)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()

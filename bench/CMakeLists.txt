# Benchmarks are opt-in (GSX_BUILD_BENCH), one folder per workload; never run as tests.
foreach(workload dem network pipeline)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${workload}/CMakeLists.txt)
    add_subdirectory(${workload})
  endif()
endforeach()

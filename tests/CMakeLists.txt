# Tiers mirror the source. Labels: unit, physics, integration; "slow" marks tests the sanitizer
# build skips. Each tier folder has its own CMakeLists.txt.
foreach(tier unit/dem unit/network unit/pipeline physics integration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tier}/CMakeLists.txt)
    add_subdirectory(${tier})
  endif()
endforeach()

# Tiers mirror the source. Labels: unit, physics, integration; "slow" marks tests the sanitizer
# build skips. Each tier folder has its own CMakeLists.txt.
foreach(tier unit/dem unit/network unit/pipeline physics integration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tier}/CMakeLists.txt)
    add_subdirectory(${tier})
  endif()
endforeach()

# A real layer workdir for the Python tests (tests/integration/tiny_layer.json, seconds), made
# once per ctest run by a fixture.
set(GSX_TINY_LAYER_WORKDIR ${CMAKE_CURRENT_BINARY_DIR}/tiny_layer_workdir)
add_test(NAME TinyLayer.Workdir
         COMMAND sh -c "rm -rf \"$1\" && \"$0\" run \"$2\" --workdir \"$1\" --progress log"
                 $<TARGET_FILE:gsx> ${GSX_TINY_LAYER_WORKDIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/integration/tiny_layer.json)
set_tests_properties(TinyLayer.Workdir PROPERTIES LABELS integration
                     FIXTURES_SETUP tiny_layer_workdir)

# Debian's python3 first, where python3-pandas and python3-vtk9 install (not another one earlier
# on PATH).
find_program(GSX_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(GSX_PYTHON3 NAMES python3 REQUIRED)
set(GSX_PYTHON_TEST_ENVIRONMENT
    "GSX_SYNTHETIC=$<TARGET_FILE:gsx_synthetic>;GSX_BINARY=$<TARGET_FILE:gsx>;GSX_LAYER_WORKDIR=${GSX_TINY_LAYER_WORKDIR};PYTHONPATH=${PROJECT_SOURCE_DIR}/python;PYTHONDONTWRITEBYTECODE=1")

# The Python reader (python/gsx_reader.py) on workdirs gsx_synthetic writes and on the real
# layer workdir's snapshots.
add_test(NAME PythonReader.Workdir
         COMMAND ${GSX_PYTHON3} -m unittest discover -s ${PROJECT_SOURCE_DIR}/python/tests -v)
set_tests_properties(PythonReader.Workdir PROPERTIES LABELS integration TIMEOUT 600
  FIXTURES_REQUIRED tiny_layer_workdir ENVIRONMENT "${GSX_PYTHON_TEST_ENVIRONMENT}")

# gsx's VTK files read back by Debian's VTK (python3-vtk9): a known scene and the layer workdir.
add_test(NAME VtkFiles.ReadByVtk
         COMMAND ${GSX_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/integration/vtk_files_test.py -v)
set_tests_properties(VtkFiles.ReadByVtk PROPERTIES LABELS integration TIMEOUT 300
  FIXTURES_REQUIRED tiny_layer_workdir ENVIRONMENT "${GSX_PYTHON_TEST_ENVIRONMENT}")

# gsx network on Debian's LIGGGHTS' own dumps against networkx on the same dumps, and the tiny
# layer exported to LIGGGHTS and sheared there against gsx's shear of it (liggghts and
# python3-networkx from scripts/install-deps.sh --tests; GSX_REQUIRE_LIGGGHTS=1 fails without).
add_test(NAME LiggghtsDumps.AgainstNetworkx
         COMMAND ${GSX_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/integration/liggghts_dumps_test.py -v)
set_tests_properties(LiggghtsDumps.AgainstNetworkx PROPERTIES LABELS integration TIMEOUT 300
  FIXTURES_REQUIRED tiny_layer_workdir ENVIRONMENT "${GSX_PYTHON_TEST_ENVIRONMENT}")

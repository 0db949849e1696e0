# One GoogleTest executable per layer folder: tests/<layer>/*.cpp -> polydem_tests_<layer>.
# Tests that need deck files or the executable find them through these definitions.
include(GoogleTest)

set(POLYDEM_TEST_DEFS
    POLYDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    POLYDEM_BINARY_DIR="${PROJECT_BINARY_DIR}"
    POLYDEM_EXECUTABLE="$<TARGET_FILE:polydem>"
    POLYDEM_HAVE_MPI=${POLYDEM_HAVE_MPI}
    POLYDEM_MPIEXEC="${MPIEXEC_EXECUTABLE}")

function(polydem_test_layer folder library)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT _sources)
    return()
  endif()
  add_executable(polydem_tests_${folder} ${_sources})
  target_link_libraries(polydem_tests_${folder} PRIVATE ${library} GTest::gtest GTest::gtest_main)
  target_include_directories(polydem_tests_${folder} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(polydem_tests_${folder} PRIVATE ${POLYDEM_TEST_DEFS})
  if(folder STREQUAL "decks" OR folder STREQUAL "io")
    add_dependencies(polydem_tests_${folder} polydem)  # these run the executable
  endif()
  # Long physics validation runs (suites named *Validation) carry the label `validation`, so that
  # the default suite (ctest -LE validation) stays fast.
  gtest_discover_tests(polydem_tests_${folder}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    DISCOVERY_TIMEOUT 60
    TEST_FILTER "-*Validation*.*"
    PROPERTIES LABELS "${folder}" ENVIRONMENT "OMP_NUM_THREADS=1")
  gtest_discover_tests(polydem_tests_${folder}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    DISCOVERY_TIMEOUT 60
    TEST_FILTER "*Validation*.*"
    PROPERTIES LABELS "validation;${folder}" ENVIRONMENT "OMP_NUM_THREADS=1" TIMEOUT 3600)
endfunction()

polydem_test_layer(util polydem_util)
polydem_test_layer(core polydem_core)
polydem_test_layer(physics polydem_physics)
polydem_test_layer(boundary polydem_boundary)
polydem_test_layer(fluid polydem_fluid)
polydem_test_layer(sim polydem_analysis)
polydem_test_layer(analysis polydem_analysis)
polydem_test_layer(io polydem_io)
polydem_test_layer(script polydem_script)
polydem_test_layer(commands polydem_script)
polydem_test_layer(decks polydem_script)

# The post-processing tools (tools/*.py) are tested with pytest on Debian's Python (numpy,
# matplotlib and python3-pytest, installed by scripts/setup.sh), in the source tree without
# writing into it (no cache, no bytecode).
add_test(NAME tools_pytest
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/tools
                 --ignore=tests/tools/test_study_seeds.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The study on tiny samples with two seeds under mpirun (about 45 s): a test of its own, so that
# ctest -j runs it beside the others.
add_test(NAME study_seeds_pytest
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/tools/test_study_seeds.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_pytest study_seeds_pytest PROPERTIES LABELS tools TIMEOUT 900
                     ENVIRONMENT "MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1;POLYDEM_EXECUTABLE=$<TARGET_FILE:polydem>;OMP_NUM_THREADS=1")

# No #include in src/ points up a layer (util -> core -> ... -> app): linking catches a call
# into a higher layer but not an include of a header that is all inline. scripts/check_layers.py
# reads the order from its LAYERS list; tests/tools/test_check_layers.py tests the script.
add_test(NAME include_layers
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(include_layers PROPERTIES LABELS layers TIMEOUT 60
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

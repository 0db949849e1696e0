cmake_minimum_required(VERSION 3.25)
project(polydem VERSION 0.1.0 LANGUAGES C CXX)

# polydem: 2D discrete-element simulation of granular soil made of convex polygons.
# Layers (each its own target, a lower one never links a higher one):
#   util -> core -> physics -> boundary -> fluid -> sim -> analysis -> io -> script -> app
# Nor may a lower layer include a higher one. Linking does not catch that for a header that is
# all inline (a struct, a constexpr); scripts/check_layers.py does (ctest include_layers).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(POLYDEM_TESTS "Build the GoogleTest suite" ON)
option(POLYDEM_BENCH "Build the benchmark" ON)
option(POLYDEM_FUZZ "Build the libFuzzer targets for the deck interpreter (needs clang)" OFF)
option(POLYDEM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POLYDEM_MPI "Use MPI, when CMake finds it, for -partition (sweeps over partitions)" ON)

# Determinism: no floating-point contraction (FMA) anywhere, so that results do not
# depend on what the compiler fuses; same deck, same numbers on every x86_64 machine.
add_compile_options(-ffp-contract=off)
set(POLYDEM_WARNINGS -Wall -Wextra)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# MPI is optional: it only lets `polydem -partition MxN` run one simulation per process under
# mpirun or srun (src/app/ alone uses it). Without it polydem builds as before and -partition
# says that MPI is not built in. Debian: libopenmpi-dev (and openmpi-bin for mpirun).
set(POLYDEM_HAVE_MPI 0)
if(POLYDEM_MPI)
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    set(POLYDEM_HAVE_MPI 1)
    message(STATUS "polydem: MPI found (${MPI_C_LIBRARIES}); -partition is built in")
  else()
    message(STATUS "polydem: MPI not found; -partition is not built in")
  endif()
endif()

# A CMake imported target for HDF5 (FindHDF5 of CMake 3.25 provides hdf5::hdf5 and hdf5::hdf5_cpp).
if(NOT TARGET hdf5::hdf5_cpp)
  message(FATAL_ERROR "HDF5 C++ bindings not found (install libhdf5-dev)")
endif()

# Sanitizers (scripts/sanitize.sh, and the fuzz build): everything, the test suite included, is
# built with AddressSanitizer and UndefinedBehaviorSanitizer, a conversion of a NaN or an out
# of range double to an integer included; the first report stops the program.
if(POLYDEM_FUZZ)
  set(POLYDEM_SANITIZE ON)
endif()
if(POLYDEM_SANITIZE)
  set(POLYDEM_SANITIZERS -fsanitize=address,undefined,float-cast-overflow
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${POLYDEM_SANITIZERS} -g)
  add_link_options(${POLYDEM_SANITIZERS})
endif()

# Fuzzing (tests/fuzz/, run by scripts/fuzz.sh): needs clang. Two libFuzzer targets, both on the
# sanitized build: polydem_fuzz_deck runs the deck language alone (parser, substitution,
# expressions, control flow), polydem_fuzz_run runs decks with every command on tiny samples
# (geometry, value checks, motion guards, restarts). ctest -L fuzz-short fuzzes each for 10 s,
# starting from the seed corpus.
if(POLYDEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "POLYDEM_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  enable_testing()
  foreach(_mode deck run)
    add_executable(polydem_fuzz_${_mode} tests/fuzz/fuzz_${_mode}.cpp)
    target_compile_options(polydem_fuzz_${_mode} PRIVATE ${POLYDEM_WARNINGS})
    target_link_libraries(polydem_fuzz_${_mode} PRIVATE polydem_script)
    target_link_options(polydem_fuzz_${_mode} PRIVATE -fsanitize=fuzzer)
    # New inputs go to the build tree; the seed corpus in the source tree is only read.
    set(_corpus ${PROJECT_BINARY_DIR}/fuzz-corpus-${_mode})
    file(MAKE_DIRECTORY ${_corpus})
    set(_seeds ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus)
    set(_dict ${PROJECT_SOURCE_DIR}/tests/fuzz/deck.dict)
    if(_mode STREQUAL "run")
      set(_seeds ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus_run)
      set(_dict ${PROJECT_SOURCE_DIR}/tests/fuzz/run.dict)
    endif()
    add_test(NAME fuzz_${_mode}_short
             COMMAND polydem_fuzz_${_mode} -max_total_time=10 -timeout=10 -rss_limit_mb=2048
                     -dict=${_dict} ${_corpus} ${_seeds})
    set_tests_properties(fuzz_${_mode}_short PROPERTIES LABELS fuzz-short TIMEOUT 120)
  endforeach()
endif()

add_subdirectory(src)

if(POLYDEM_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(POLYDEM_BENCH)
  add_subdirectory(bench)
endif()

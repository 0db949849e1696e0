cmake_minimum_required(VERSION 3.25)
project(polydem VERSION 0.1.0 LANGUAGES C CXX)

# polydem: 2D discrete-element simulation of granular soil made of convex polygons.
# Layers (each its own target, a lower one never links a higher one):
#   util -> core -> physics -> boundary -> fluid -> sim -> analysis -> io -> script -> app

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(POLYDEM_TESTS "Build the GoogleTest suite" ON)
option(POLYDEM_BENCH "Build the benchmark" ON)
option(POLYDEM_FUZZ "Build the libFuzzer target for the deck interpreter (needs clang)" OFF)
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

# Fuzzing the deck interpreter (tests/fuzz/, run by scripts/fuzz.sh): needs clang. Everything is
# built with AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's coverage; the fuzz
# target links libFuzzer. ctest -L fuzz-short fuzzes for 10 s, starting from the seed corpus.
if(POLYDEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "POLYDEM_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(POLYDEM_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer)
  add_compile_options(${POLYDEM_SANITIZERS} -fsanitize=fuzzer-no-link -g)
  add_link_options(${POLYDEM_SANITIZERS})
  add_executable(polydem_fuzz_deck tests/fuzz/fuzz_deck.cpp)
  target_compile_options(polydem_fuzz_deck PRIVATE ${POLYDEM_WARNINGS})
  target_link_libraries(polydem_fuzz_deck PRIVATE polydem_script)
  target_link_options(polydem_fuzz_deck PRIVATE -fsanitize=fuzzer)
  # New inputs go to the build tree; the seed corpus in the source tree is only read.
  set(POLYDEM_FUZZ_CORPUS ${PROJECT_BINARY_DIR}/fuzz-corpus)
  file(MAKE_DIRECTORY ${POLYDEM_FUZZ_CORPUS})
  enable_testing()
  add_test(NAME fuzz_deck_short
           COMMAND polydem_fuzz_deck -max_total_time=10 -timeout=10 -rss_limit_mb=2048
                   -dict=${PROJECT_SOURCE_DIR}/tests/fuzz/deck.dict
                   ${POLYDEM_FUZZ_CORPUS} ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus)
  set_tests_properties(fuzz_deck_short PROPERTIES LABELS fuzz-short TIMEOUT 120)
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

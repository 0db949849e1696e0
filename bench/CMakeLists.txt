# The engine benchmark (see bench_shear.cpp): build/bench/polydem_bench
add_executable(polydem_bench bench_shear.cpp)
target_link_libraries(polydem_bench PRIVATE polydem_io)
target_include_directories(polydem_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(polydem_bench PRIVATE ${POLYDEM_WARNINGS})

# ---- bench_overlap: narrow-phase micro-benchmark (owned by core geometry) -----------------
# build/bench/bench_overlap; needs Google Benchmark (Debian: libbenchmark-dev). Skipped when
# the library is absent so that the rest of the build does not depend on it.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_overlap bench_overlap.cpp)
  target_link_libraries(bench_overlap PRIVATE polydem_core benchmark::benchmark)
  target_compile_options(bench_overlap PRIVATE ${POLYDEM_WARNINGS})
else()
  message(STATUS "Google Benchmark not found: bench_overlap not built")
endif()
# ---- end bench_overlap ---------------------------------------------------------------------

# ---- bench_fluid: measurements of the pore network (owned by the fluid layer) --------------
# build/bench/bench_fluid --restart FILE ...; see bench_fluid.cpp.
add_executable(bench_fluid bench_fluid.cpp)
target_link_libraries(bench_fluid PRIVATE polydem_io)
target_compile_options(bench_fluid PRIVATE ${POLYDEM_WARNINGS})
# ---- end bench_fluid -----------------------------------------------------------------------

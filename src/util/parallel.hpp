#pragma once
// Loops over fewer items than this run on one thread: below it the cost of waking the team
// (microseconds, far more on a loaded machine) exceeds the work. Results do not depend on it:
// every parallel loop writes per-item slots only.
#ifdef _OPENMP
#include <omp.h>
#endif

namespace polydem {
constexpr long kParallelThreshold = 256;

// OpenMP queries that also compile without OpenMP (one thread).
#ifdef _OPENMP
inline int max_threads() { return omp_get_max_threads(); }
inline int thread_index() { return omp_get_thread_num(); }
inline int team_size() { return omp_get_num_threads(); }
inline void set_max_threads(int threads) { omp_set_num_threads(threads); }
#else
inline int max_threads() { return 1; }
inline int thread_index() { return 0; }
inline int team_size() { return 1; }
inline void set_max_threads(int) {}
#endif
}  // namespace polydem

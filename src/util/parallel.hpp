#pragma once
// Loops over fewer items than this run on one thread: below it the cost of waking the team
// (microseconds, far more on a loaded machine) exceeds the work. Results do not depend on it:
// every parallel loop writes per-item slots only.
namespace polydem {
constexpr long kParallelThreshold = 256;
}  // namespace polydem

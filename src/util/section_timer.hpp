#pragma once
// Wall-clock time per section of the step loop, as in LAMMPS's timing breakdown: each lap()
// charges the time since the previous lap to one section. A lap costs one clock read (tens of
// nanoseconds, against hundreds of microseconds for a step of 1,000 polygons).
#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>

namespace polydem {

// Pore: the pore network of the cylinder method (volumes, pressure solve, remesh, forces).
enum class Section { Neigh, Pair, Update, Pore, Stage, Output, Other };
constexpr std::size_t kSectionCount = 7;
constexpr std::array<const char*, kSectionCount> kSectionNames = {
    "Neigh", "Pair", "Update", "Pore", "Stage", "Output", "Other"};

class SectionTimer {
public:
  using clock = std::chrono::steady_clock;
  void start() {
    seconds_.fill(0.0);
    mark_ = clock::now();
  }
  void lap(Section s) {
    const clock::time_point now = clock::now();
    seconds_[static_cast<std::size_t>(s)] += std::chrono::duration<double>(now - mark_).count();
    mark_ = now;
  }
  // A lap of which `part_seconds` (at most all of it) went to another section: the pore step
  // that one thread runs while the others evaluate pairs.
  void lap(Section s, Section part, double part_seconds) {
    const clock::time_point now = clock::now();
    const double all = std::chrono::duration<double>(now - mark_).count();
    const double p = std::min(std::max(part_seconds, 0.0), all);
    seconds_[static_cast<std::size_t>(part)] += p;
    seconds_[static_cast<std::size_t>(s)] += all - p;
    mark_ = now;
  }
  const std::array<double, kSectionCount>& seconds() const { return seconds_; }

private:
  std::array<double, kSectionCount> seconds_{};
  clock::time_point mark_ = clock::now();
};

}  // namespace polydem

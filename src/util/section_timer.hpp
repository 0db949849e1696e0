#pragma once
// Wall-clock time per section of the step loop, as in LAMMPS's timing breakdown: each lap()
// charges the time since the previous lap to one section. A lap costs one clock read (tens of
// nanoseconds, against hundreds of microseconds for a step of 1,000 polygons).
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
  const std::array<double, kSectionCount>& seconds() const { return seconds_; }

private:
  std::array<double, kSectionCount> seconds_{};
  clock::time_point mark_ = clock::now();
};

}  // namespace polydem

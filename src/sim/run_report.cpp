// What the log says about a run: the LAMMPS-style time per section of the step.
#include <cstdio>

#include "sim/simulation.hpp"
#include "util/log.hpp"

namespace polydem {

// The LAMMPS-style breakdown of the loop time: what each part of the step cost.
void Simulation::log_section_table(const RunSummary& summary) const {
  double total = 0.0;
  for (double t : summary.section_seconds) total += t;
  log_->line("Section |  time (s)  | %total");
  for (std::size_t k = 0; k < kSectionCount; ++k) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%-7s | %10.4g | %6.2f", kSectionNames[k],
                  summary.section_seconds[k],
                  total > 0.0 ? 100.0 * summary.section_seconds[k] / total : 0.0);
    log_->line(buf);
  }
}

}  // namespace polydem

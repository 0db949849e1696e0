// What the log says about a run: the progress line of a long one, and at its end the loop time,
// the speed and the LAMMPS-style time per section of the step.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "sim/simulation.hpp"
#include "util/log.hpp"

namespace polydem {

namespace {

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(seconds, 0.0));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

}  // namespace

// "shear: step 120000, 35% done, about 0:02:10 left": the stage's own progress where it knows
// it (a shear's strain), else the fraction of the steps. The time left is the steps the stage
// still needs at its present pace (a shear's rate in force, which the inertial cap may have cut
// to a hundredth) times the wall time per step so far, where the stage knows them; else the
// time so far scaled by the fraction done.
void Simulation::report_progress(const Stage* stage, long done, long steps, double elapsed) const {
  std::ostringstream os;
  os << (stage ? stage->name() : std::string("run")) << ": step " << step_ << ", "
     << static_cast<int>(100.0 * progress_fraction(stage, done, steps)) << "% done";
  const std::string note = stage ? stage->progress_note(*this) : std::string();
  if (!note.empty()) os << ", " << note;
  const double left = time_left(stage, done, steps, elapsed);
  if (left >= 0.0) os << ", about " << format_duration(left) << " left";
  log_->progress(os.str());
}

double Simulation::progress_fraction(const Stage* stage, long done, long steps) const {
  if (stage && stage->progress(*this) >= 0.0) return stage->progress(*this);
  return static_cast<double>(done) / static_cast<double>(steps);
}

double Simulation::time_left(const Stage* stage, long done, long steps, double elapsed) const {
  const double steps_left = stage ? stage->steps_left(*this) : -1.0;
  if (steps_left >= 0.0 && done > 0) return steps_left * elapsed / static_cast<double>(done);
  const double fraction = progress_fraction(stage, done, steps);
  return fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : -1.0;
}

void Simulation::log_run_summary(const RunSummary& summary) const {
  std::ostringstream os;
  os << "Loop time of " << summary.wall_seconds << " on " << summary.threads << " threads for "
     << summary.steps << " steps with " << particles_.size() << " particles";
  log_->line(os.str());
  const double rate = summary.wall_seconds > 0.0 ? static_cast<double>(summary.steps) *
                                                       particles_.size() / summary.wall_seconds
                                                 : 0.0;
  std::ostringstream perf;
  perf.precision(4);
  perf << "Performance: " << rate << " particle-steps/s";
  log_->line(perf.str());
  if (summary.steps == 0) return;
  // The breakdown of the loop time: what each part of the step cost.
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

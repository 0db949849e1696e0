#include "io/output_interval.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "analysis/soil.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem {

namespace {

// floor(ea / DE), with a relative tolerance of 1e-9 so that a strain that reaches a multiple up
// to rounding (0.03 / 0.01 = 2.9999999999999996) counts as having reached it.
long strain_index(const Simulation& sim, double every) {
  const double ratio = lab_strains(sim).axial / every;
  if (!std::isfinite(ratio)) return 0;
  const double index = std::floor(ratio + 1e-9 * std::max(1.0, std::fabs(ratio)));
  return static_cast<long>(std::clamp(index, -1e15, 1e15));  // any strain, no overflow
}

}  // namespace

OutputInterval OutputInterval::steps(long every) {
  if (every < 0) throw Error("the output interval must be non-negative");
  OutputInterval interval;
  interval.steps_ = every;
  return interval;
}

OutputInterval OutputInterval::axial_strain(double strain) {
  if (!(strain > 0.0) || !(strain < 1.0))
    throw Error("the strain interval must be in (0, 1), got " + std::to_string(strain));
  OutputInterval interval;
  interval.strain_ = strain;
  return interval;
}

std::string OutputInterval::describe() const {
  std::ostringstream os;
  if (by_strain())
    os << "every " << strain_ << " of axial strain";
  else
    os << "every " << steps_ << " steps";
  return os.str();
}

bool OutputInterval::due(const Simulation& sim) const {
  if (by_strain()) return strain_index(sim, strain_) > strain_index_;
  return steps_ > 0 && sim.step() % steps_ == 0;
}

void OutputInterval::mark_written(const Simulation& sim) {
  if (by_strain()) strain_index_ = strain_index(sim, strain_);
}

}  // namespace polydem

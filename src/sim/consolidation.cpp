// Consolidation (ConsolidationStage, sim/laboratory.hpp): isotropic, K0 or a held stress ratio,
// each pair of faces driven by its control (sim/stress_path.hpp) until the sample is in
// equilibrium at the target, then a hold with the faces still.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "sim/laboratory.hpp"
#include "sim/pore_pressure.hpp"
#include "sim/simulation.hpp"
#include "sim/value_checks.hpp"
#include "util/error.hpp"

namespace polydem {

ConsolidationStage::ConsolidationStage(ConsolidationOptions options, Measure unbalanced_force_ratio)
    : options_(options), ufr_(std::move(unbalanced_force_ratio)) {
  if (!(options_.pressure > 0.0)) throw Error("the consolidation pressure must be positive");
  if (!(options_.tolerance > 0.0)) throw Error("tol must be positive");
  if (options_.check_every < 1) options_.check_every = 1;
  const double p = options_.pressure;
  axes_[kPairY] = AxisControl::stress(p);
  switch (options_.path) {
    case ConsolidationPath::Isotropic:
      axes_[kPairX] = AxisControl::stress(p);
      break;
    case ConsolidationPath::K0:
      axes_[kPairX] = AxisControl::held();  // zero lateral strain
      break;
    case ConsolidationPath::Ratio: {
      const std::string problem = stress_ratio_problem(options_.ratio);
      if (!problem.empty()) throw Error("ratio K: " + problem);
      axes_[kPairX] = AxisControl::coupled(Coupling::Ratio, options_.ratio);
      break;
    }
  }
}

std::string stress_ratio_problem(double ratio) {
  if (ratio > 0.0 && ratio <= 1.0) return "";
  return "the stress ratio s3/s1 must be in (0, 1], the axial stress the major one (got " +
         value_text(ratio) + ")";
}

double ConsolidationStage::stress_ratio(const Simulation& sim) {
  const double t = sim.thickness();
  const double axial = pair_stress(sim.boundary(), kPairY, t);
  return axial > 0.0 ? pair_stress(sim.boundary(), kPairX, t) / axial : 0.0;
}

void ConsolidationStage::setup(Simulation& sim) {
  require_sample(sim, "consolidate");
  sim.remove_force(PorePressure::kKind);  // consolidation is drained: the pore water goes
  servo_ = make_servo(sim, options_.alpha, options_.max_speed);
  passed_ = 0;
  hold_start_ = -1;
  restarts_ = 0;
  converged_ = false;
}

bool ConsolidationStage::stresses_within_tolerance(const Simulation& sim) const {
  const double t = sim.thickness();
  const double p = options_.pressure;
  const double tol = options_.tolerance;
  if (std::fabs(pair_stress(sim.boundary(), kPairY, t) - p) > tol * p) return false;
  switch (options_.path) {
    case ConsolidationPath::Isotropic:
      return std::fabs(pair_stress(sim.boundary(), kPairX, t) - p) <= tol * p;
    case ConsolidationPath::K0:
      return true;  // the lateral stress is what the sample gives
    case ConsolidationPath::Ratio:
      return std::fabs(stress_ratio(sim) - options_.ratio) <= tol * options_.ratio;
  }
  return true;
}

void ConsolidationStage::end_of_step(Simulation& sim) {
  // The wall forces are those of this step's force evaluation.
  if (sim.step() % options_.check_every == 0) {
    last_ufr_ = ufr_ ? ufr_(sim) : 0.0;
    if (first_ufr_ < 0.0) first_ufr_ = last_ufr_;
    const bool passes = stresses_within_tolerance(sim) && last_ufr_ < options_.ufr_limit;
    if (!passes) {
      passed_ = 0;
      if (holding()) ++restarts_;
      hold_start_ = -1;
    } else if (holding()) {
      converged_ = sim.step() - hold_start_ >= options_.hold_steps;
    } else if (++passed_ >= options_.checks_needed) {
      hold_start_ = sim.step();
      converged_ = options_.hold_steps <= 0;
    }
  }
  if (holding() || converged_) {
    sim.boundary().stop();
    return;
  }
  const double axial = pair_stress(sim.boundary(), kPairY, sim.thickness());
  for (int pair : {kPairX, kPairY}) drive_axis(sim.boundary(), pair, axes_[pair], servo_, axial);
}

double ConsolidationStage::progress(const Simulation& sim) const {
  if (converged_) return 1.0;
  const double t = sim.thickness();
  // The stress the path waits for: on the K0 path only the axial one.
  const double axial = pair_stress(sim.boundary(), kPairY, t);
  const double reached = options_.path == ConsolidationPath::Isotropic
                             ? std::min(pair_stress(sim.boundary(), kPairX, t), axial)
                             : axial;
  const double stress = std::clamp(reached / options_.pressure, 0.0, 1.0);
  // The ratio falls roughly exponentially: progress on a log scale from the first check.
  double settling = 0.0;
  if (last_ufr_ >= 0.0 && first_ufr_ > options_.ufr_limit && last_ufr_ > 0.0)
    settling = std::log(first_ufr_ / last_ufr_) / std::log(first_ufr_ / options_.ufr_limit);
  else if (last_ufr_ >= 0.0 && last_ufr_ < options_.ufr_limit)
    settling = 1.0;
  settling = std::clamp(settling, 0.0, 1.0);
  double hold = 0.0;
  if (holding() && options_.hold_steps > 0)
    hold =
        std::clamp(static_cast<double>(sim.step() - hold_start_) / options_.hold_steps, 0.0, 1.0);
  return 0.5 * stress + 0.3 * settling + 0.2 * hold;
}

std::string ConsolidationStage::report(const Simulation& sim) const {
  std::ostringstream os;
  const double t = sim.thickness();
  // + 0.0: a stress of -0 (no contact on a wall) prints as 0.
  os << "wall stresses x " << pair_stress(sim.boundary(), kPairX, t) + 0.0 << " Pa, y "
     << pair_stress(sim.boundary(), kPairY, t) + 0.0 << " Pa (target " << options_.pressure
     << " Pa +- " << options_.tolerance * 100.0 << "%";
  if (options_.path != ConsolidationPath::Isotropic) os << " on y";
  os << ")";
  if (options_.path == ConsolidationPath::K0) os << ", s3/s1 K0 " << stress_ratio(sim);
  if (options_.path == ConsolidationPath::Ratio)
    os << ", s3/s1 " << stress_ratio(sim) << " (target " << options_.ratio << " +- "
       << options_.tolerance * 100.0 << "%)";
  os << ", unbalanced force ratio ";
  if (last_ufr_ >= 0.0)
    os << last_ufr_;
  else
    os << "not checked";
  os << " (limit " << options_.ufr_limit << ")";
  if (converged_ && options_.hold_steps > 0) {
    os << ", held " << options_.hold_steps << " steps with the walls still";
    if (restarts_ > 0) os << " (after " << restarts_ << " failed holds)";
  } else if (!converged_ && restarts_ > 0) {
    os << ", " << restarts_ << " holds failed";
  }
  return os.str();
}

}  // namespace polydem

// Isotropic consolidation (ConsolidationStage, sim/laboratory.hpp): both pairs of faces servo
// at the target until the sample is in equilibrium there, then a hold with the faces still.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "sim/laboratory.hpp"
#include "sim/pore_pressure.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem {

ConsolidationStage::ConsolidationStage(ConsolidationOptions options, Measure unbalanced_force_ratio)
    : options_(options), ufr_(std::move(unbalanced_force_ratio)) {
  if (!(options_.pressure > 0.0)) throw Error("the consolidation pressure must be positive");
  if (!(options_.tolerance > 0.0)) throw Error("tol must be positive");
  if (options_.check_every < 1) options_.check_every = 1;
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
  for (int pair : {kPairX, kPairY})
    if (std::fabs(pair_stress(sim.boundary(), pair, t) - p) > options_.tolerance * p) return false;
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
  for (int pair : {kPairX, kPairY}) servo_pair(sim.boundary(), pair, options_.pressure, servo_);
}

double ConsolidationStage::progress(const Simulation& sim) const {
  if (converged_) return 1.0;
  const double t = sim.thickness();
  const double reached =
      std::min(pair_stress(sim.boundary(), kPairX, t), pair_stress(sim.boundary(), kPairY, t));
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
     << " Pa +- " << options_.tolerance * 100.0 << "%), unbalanced force ratio ";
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

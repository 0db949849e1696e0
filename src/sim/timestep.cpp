// The time step of the Simulation: fixed, or automatic (a fraction of the critical step of the
// contacts, bounded by the force terms').
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem {

double Simulation::critical_timestep() const {
  double dt = 0.0;
  const double box_kn = boundary_->present() ? boundary_->normal_stiffness() : -1.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Material& m = materials_[particles_.material[i]];
    const Shape& s = shapes_[particles_.shape[i]];
    double k = std::max(effective_normal_stiffness(contact_, m.kn, 2.0 * s.radius), m.ks);
    if (box_kn > 0.0) k = std::max(k, effective_normal_stiffness(contact_, box_kn, 2.0 * s.radius));
    if (k <= 0.0) continue;
    const double r = s.radius;
    const double translation = std::sqrt(particles_.mass[i] / k);
    const double rotation = std::sqrt(particles_.inertia[i] / (k * r * r));
    const double local = 2.0 * std::min(translation, rotation);
    if (dt == 0.0 || local < dt) dt = local;
  }
  return dt;
}

std::string Simulation::set_timestep(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw Error("time step must be positive");
  dt_fixed_ = dt;
  dt_auto_ = false;
  const double crit = critical_timestep();
  if (!(crit > 0.0 && dt > 0.2 * crit)) return "";
  std::ostringstream os;
  os << "time step " << dt << " s is more than 0.2 of the critical step " << crit
     << " s: the run may be unstable";
  return os.str();
}

void Simulation::set_timestep_auto(double safety) {
  if (!(safety > 0.0) || safety > 1.0) throw Error("auto time step safety must be in (0, 1]");
  dt_auto_ = true;
  dt_safety_ = safety;
}

double Simulation::timestep() const {
  if (!dt_auto_) return dt_fixed_;
  double dt = dt_safety_ * critical_timestep();
  for (const auto& term : forces_) dt = std::min(dt, term->timestep_bound());
  return dt;
}

}  // namespace polydem

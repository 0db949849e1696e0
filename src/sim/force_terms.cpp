// The force terms in the step loop (sim/force_term.hpp): their deferred work, their forces on
// the particles summed by order before the particle pass, and their forces on the walls.
#include <algorithm>
#include <array>

#include "sim/simulation.hpp"

namespace polydem {

void Simulation::complete_force_terms() {
  bool any = false;
  for (const auto& term : forces_) {
    any = any || term->pending();
    term->complete(*this);
  }
  if (any) set_wall_term_forces();
}

void Simulation::sum_term_forces(long first, long last) {
  for (int order = 0; order < 2; ++order) {
    if (term_force_[order].empty()) continue;
    Vec2* force = term_force_[order].data();
    double* torque = term_torque_[order].data();
    std::fill(force + first, force + last, Vec2{});
    std::fill(torque + first, torque + last, 0.0);
    for (const auto& term : forces_)
      if (static_cast<int>(term->order()) == order)
        term->add_particle_forces(*this, first, last, force, torque);
  }
}

ExternalForces Simulation::term_forces(ForceTerm::Order order) const {
  const int k = static_cast<int>(order);
  if (term_force_[k].empty()) return {};
  return {term_force_[k].data(), term_torque_[k].data()};
}

Vec2 Simulation::term_force_on(std::size_t i) const {
  Vec2 f;
  const auto& before = term_force_[static_cast<int>(ForceTerm::Order::BeforeContacts)];
  const auto& after = term_force_[static_cast<int>(ForceTerm::Order::AfterContacts)];
  if (i < before.size()) f = before[i];
  if (i < after.size()) f += after[i];
  return f;
}

void Simulation::set_wall_term_forces() {
  std::array<double, kWallCount> sum{};
  for (const auto& term : forces_) {
    const std::array<double, kWallCount> f = term->boundary_forces();
    for (int s = 0; s < kWallCount; ++s) sum[s] += f[s];
  }
  boundary_->set_term_forces(sum);
}

}  // namespace polydem

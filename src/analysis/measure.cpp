#include "analysis/measure.hpp"

#include "sim/simulation.hpp"

namespace polydem {

double kinetic_energy(const Simulation& sim) {
  const Particles& p = sim.particles();
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.5 * (p.mass[i] * norm2(p.velocity[i]) + p.inertia[i] * p.omega[i] * p.omega[i]);
  return e;
}

Vec2 momentum(const Simulation& sim) {
  const Particles& p = sim.particles();
  Vec2 m;
  for (std::size_t i = 0; i < p.size(); ++i) m += p.velocity[i] * p.mass[i];
  return m;
}

std::size_t contact_count(const Simulation& sim) { return sim.contacts().touching_count(); }

double coordination_number(const Simulation& sim) {
  const std::size_t n = sim.particles().size();
  return n ? 2.0 * static_cast<double>(contact_count(sim)) / static_cast<double>(n) : 0.0;
}

double unbalanced_force_ratio(const Simulation& sim) {
  const Particles& p = sim.particles();
  const ContactList& c = sim.contacts();
  double net = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) net += norm(p.force[i]);
  double contact_sum = 0.0;
  std::size_t touching = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.touching[k]) continue;
    contact_sum += norm(c.force[k]);
    ++touching;
  }
  for (int s = 0; s < kWallCount; ++s) {
    // Wall contacts count as contact forces too: their mean is taken per contact.
    touching += static_cast<std::size_t>(sim.boundary().face_contacts(s));
    contact_sum += norm(sim.boundary().face_force(s));
  }
  if (touching == 0 || contact_sum == 0.0 || p.empty()) return 0.0;
  return (net / static_cast<double>(p.size())) / (contact_sum / static_cast<double>(touching));
}

}  // namespace polydem

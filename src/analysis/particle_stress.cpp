#include "analysis/particle_stress.hpp"

#include <cmath>

#include "core/overlap.hpp"
#include "physics/contact_law.hpp"
#include "sim/simulation.hpp"

namespace polydem {

double StressTensor::mean() const { return 0.5 * (xx + yy); }

double StressTensor::deviator() const {
  // s1 - s3 = 2 * radius of Mohr's circle.
  const double half_difference = 0.5 * (xx - yy);
  return 2.0 * std::sqrt(half_difference * half_difference + xy * xy);
}

StressTensor love_weber_stress(Vec2 centroid, double volume, const ParticleContactForce* contacts,
                               std::size_t count) {
  double sxx = 0.0, syy = 0.0, sxy = 0.0, syx = 0.0;
  for (std::size_t c = 0; c < count; ++c) {
    const Vec2 f = contacts[c].force;
    const Vec2 arm = contacts[c].point - centroid;
    sxx += f.x * arm.x;
    syy += f.y * arm.y;
    sxy += f.x * arm.y;
    syx += f.y * arm.x;
  }
  StressTensor s;
  if (!(volume > 0.0)) return s;
  s.xx = -sxx / volume;
  s.yy = -syy / volume;
  s.xy = -0.5 * (sxy + syx) / volume;
  return s;
}

std::vector<StressTensor> particle_stresses(const Simulation& sim) {
  const Particles& p = sim.particles();
  const ContactList& c = sim.contacts();
  // Contact forces of every particle, gathered in pair order (then walls), so the sums have an
  // order fixed by the state.
  std::vector<std::vector<ParticleContactForce>> forces(p.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (k >= c.touching.size() || !c.touching[k]) continue;
    const PairIndex pair = c.pairs[k];
    forces[pair.i].push_back({c.force[k], c.point[k]});
    forces[pair.j].push_back({-c.force[k], c.point[k]});
  }
  for (const WallContact& w : sim.boundary().touching)
    forces[w.particle].push_back({w.force, w.point});
  std::vector<StressTensor> stress(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double volume = sim.shapes()[p.shape[i]].area * sim.thickness();
    stress[i] = love_weber_stress(p.position[i], volume, forces[i].data(), forces[i].size());
  }
  return stress;
}

std::vector<int> particle_coordination(const Simulation& sim) {
  const ContactList& c = sim.contacts();
  std::vector<int> count(sim.particles().size(), 0);
  for (std::size_t k = 0; k < c.size() && k < c.touching.size(); ++k) {
    if (!c.touching[k]) continue;
    ++count[c.pairs[k].i];
    ++count[c.pairs[k].j];
  }
  return count;
}

}  // namespace polydem

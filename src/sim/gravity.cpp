#include "sim/gravity.hpp"

#include "sim/simulation.hpp"

namespace polydem {

void Gravity::add_particle_forces(const Simulation& sim, long first, long last, Vec2* force,
                                  double* /*torque*/) const {
  const std::vector<double>& mass = sim.particles().mass;
  for (long i = first; i < last; ++i) force[i] += acceleration_ * mass[i];
}

}  // namespace polydem

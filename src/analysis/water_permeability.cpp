#include "analysis/water_permeability.hpp"

#include "sim/pore_pressure.hpp"
#include "sim/simulation.hpp"

namespace polydem {

double running_permeability(const Simulation& sim, int axis) {
  const PorePressure* water = sim.find_force<PorePressure>();
  if (!water) return 0.0;
  return steady_darcy_flow(water->network(), sim.walls(), axis).permeability;
}

}  // namespace polydem

#pragma once
// The thermo keywords `kx` and `ky`: the Darcy permeability of the running cylinder shear's pore
// network (fluid/permeability.hpp), m^2; 0 without one. The `permeability` command also measures
// a sample without a running network.
#include "fluid/permeability.hpp"

namespace polydem {

class Simulation;

// axis 0: x (kx), 1: y (ky).
double running_permeability(const Simulation& sim, int axis);

}  // namespace polydem

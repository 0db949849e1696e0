#pragma once
// The pore water of the study's cylinder members (examples/study/settings.in) for the
// pore-network tests: Kw (real water's unless given), viscosity 1e-3 Pa s, pipes 450 um, u0 10
// kPa, a unit thickness, and the pressure solve held tight (closed forms to 1e-9 and better;
// the default tolerance is 10 Pa).
#include "fluid/pore_network.hpp"

namespace polydem::test {

inline PoreNetworkSettings study_water(double kw = 2.2e9) {
  PoreNetworkSettings s;
  s.kw = kw;
  s.viscosity = 1e-3;
  s.diameter = 450e-6;
  s.u0 = 10e3;
  s.thickness = 1.0;
  s.tolerance = 1e-7;
  s.refactor_iterations = 3;
  return s;
}

}  // namespace polydem::test

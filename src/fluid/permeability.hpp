#pragma once
// The Darcy permeability of the pore network (manual/commands/permeability.md): a steady solve
// under a unit pressure difference between the reservoirs of two opposite walls, the other two
// walls closed, as a permeameter does it.
//
// Steady flow in the network, pipes C_ij between pores and the wall faces' pipes C_if to the
// reservoirs (fluid/pore_network.hpp, the drains' pipes), reservoir pressures P_in on the low
// wall of the axis (left or bottom) and P_out on the high one:
//   sum_j C_ij (u_i - u_j) + sum_f C_if (u_i - P_f) = 0    for every pore i,
// (L + D) u = D P, symmetric positive definite (every pore is connected to a reservoir through
// the triangulation). The flow Q (m^3/s) enters through the low wall's faces and leaves through
// the high wall's, and crosses every section between them (tests check both).
//
// Darcy's law per unit thickness of the slab: the discharge per unit area of a section of the
// slab (height H across the flow, thickness t) is q = Q / (H t) = -(k / mu) dp/dx with
// dp/dx = -(P_in - P_out) / W, W the distance between the two walls, so
//   k = mu Q W / ((P_in - P_out) H t)    (m^2).
// The pipes' conductance is (t / 1 m) pi d^4 / (128 mu L) (one pipe per metre of slab,
// fluid/pore_geometry.hpp): Q grows as t, and k depends on neither t nor mu, only on the
// geometry and d^4. The hydraulic conductivity of water is K = k rho_w g / mu_w.
#include <vector>

#include "boundary/walls.hpp"
#include "fluid/pressure_solver.hpp"

namespace polydem {

class PoreNetwork;

// Water at 20 C for the hydraulic conductivity: density (kg/m^3), viscosity (Pa s, the reference
// study's), and standard gravity (m/s^2).
constexpr double kWaterDensity = 998.2;
constexpr double kWaterViscosity = 1.0e-3;
constexpr double kStandardGravity = 9.80665;

// The steady flow of one axis.
struct DarcyFlow {
  int axis = 0;                  // 0: x (left to right), 1: y (bottom to top)
  double pressure_drop = 0.0;    // P_in - P_out (Pa)
  double inflow = 0.0;           // Q through the low wall's faces (m^3/s)
  double outflow = 0.0;          // Q through the high wall's faces (m^3/s)
  double length = 0.0;           // W: the distance between the two walls (m)
  double section = 0.0;          // H: the walls' length across the flow (m)
  double thickness = 0.0;        // t (m)
  double permeability = 0.0;     // k (m^2)
  std::vector<double> pressure;  // u per pore (Pa)
};

// The steady flow of a pipe graph: links.pipe_* the pipes, links.drain_* the wall faces' pipes
// (all of them, open or not: those of in_side at P_in = pressure_drop, those of out_side at
// P_out = 0, the others closed). Fills pressure_drop, inflow, outflow and pressure.
DarcyFlow steady_flow(const FlowLinks& links, int in_side, int out_side, double pressure_drop);

// The network's pipes and wall faces as its last remesh made them (PoreNetwork::
// pipe_conductances, face_conductances), axis 0 from the left wall to the right one, 1 from the
// bottom to the top, with its walls' geometry and k.
DarcyFlow steady_darcy_flow(const PoreNetwork& network, const Walls& walls, int axis,
                            double pressure_drop = 1.0);

// k = mu Q W / (dP H t) (see above).
double darcy_permeability(double flow, double viscosity, double pressure_drop, double length,
                          double section, double thickness);

// K = k rho_w g / mu_w (m/s) for water (the constants above).
double hydraulic_conductivity(double permeability);

// Both axes' permeability (m^2).
struct Permeability {
  double kx = 0.0, ky = 0.0;
  double mean() const { return 0.5 * (kx + ky); }
};
Permeability network_permeability(const PoreNetwork& network, const Walls& walls);

// The pipe diameter that gives `target` where `diameter` gives `permeability`: every pipe's
// conductance goes as D^4 (uniform pipes and the throat model alike), so
// D' = D (target / permeability)^(1/4).
double diameter_for_permeability(double diameter, double permeability, double target);

}  // namespace polydem

#pragma once
// The stiffness the water adds to a grain within one time step, exactly: a displacement dq of
// particle p changes the pore volumes by G dq; the implicit step answers with du = -A^-1 G dq
// (A the flow matrix of fluid/pressure_solver.hpp at the current storage volumes and dt), and
// the pressure forces change by G^T du, so
//   K_p = G_p^T A^-1 G_p   (3 x 3 over x, y, theta).
// Without flow (C = 0) A = diag(S / Kw) and K is sum_i Kw G_ip G_ip^T / S_i, the Kw (l t)^2 / V of
// manual/physics.md, Time step; the pipes spread the compression over neighbouring pores within the
// step and make K smaller. PoreNetwork::added_stiffness is the cheap per-pore estimate of the same;
// this is the reference to measure it against (one sparse factorisation and three solves per
// particle). Both are a grain moving alone; largest_water_frequency_squared (below) takes every
// motion of all the grains together, which with stiff water is much stiffer
// (Simulation::water_step_bound takes both).
#include <vector>

#include "fluid/pore_network.hpp"

namespace polydem {

struct ParticleStiffness {
  double xx = 0.0, xy = 0.0, yy = 0.0;  // N/m
  double angle = 0.0;                   // N m / rad (the theta-theta term)
  double largest_translation() const;   // largest eigenvalue of the 2 x 2 block
};

// For the given particles (storage indices), at time step dt. flow = false drops the pipes
// (A = diag(S / Kw)): the stiffness of the water alone.
std::vector<ParticleStiffness> exact_added_stiffness(const PoreNetwork& network, double dt,
                                                     const std::vector<int>& particles,
                                                     bool flow = true);

// The largest squared angular frequency (1/s^2) the water gives the grains through one implicit
// step of length dt, collective motions included: the largest eigenvalue of
// M^-1/2 G^T A^-1 G M^-1/2 over every particle's x, y and theta (M = diag(m, m, I), by storage
// index). A grain moving alone is softened by the water flowing away to the neighbouring pores
// within the step (the diagonal, exact_added_stiffness); when all the grains around a pore, or
// of a small sealed sample, move together, the water has nowhere to go, and that mode is stiffer
// by up to Kw / (dt C) times. Power iteration (one solve with A per iteration, tens of
// iterations): a lower estimate of the eigenvalue, within 1e-4 of it when it stands apart.
double largest_water_frequency_squared(const PoreNetwork& network, double dt,
                                       const std::vector<double>& mass,
                                       const std::vector<double>& inertia);

}  // namespace polydem

#pragma once
// Soil-mechanics measurements of a biaxial sample (manual/physics.md, Conventions and Stresses):
// Love-Weber stress, principal stresses, strains, void ratio, contact fabric, inertial number,
// equivalent excess pore pressure. Read-only functions of the Simulation, computed only when asked
// (thermo rows, expressions), never on every step. Compression positive throughout.
#include <vector>

#include "core/vec2.hpp"

namespace polydem {

class Simulation;

struct Stress2 {
  double xx = 0.0, yy = 0.0, xy = 0.0;  // Pa
};

struct PrincipalStresses {
  double s1 = 0.0;  // major (largest compression), Pa
  double s3 = 0.0;  // minor, Pa
};

// Love-Weber average over the sample inside the walls, force-point form:
//   sigma_ij = -(1 / (A t)) sum_p sum_{c of p} f_i^{c on p} (x_c - x_p)_j, symmetrised,
// over particle-particle and particle-wall contacts. For a particle pair the two terms add up to
// -f_on_i (x) (x_j - x_i), the usual branch-vector form; wall contacts enter with their force
// point (the overlap centroid) so that in equilibrium the average equals the wall stresses.
// A = area inside the walls. Wall contact forces are re-evaluated from the stored tangential
// springs at the current positions (the walls keep only their totals). Throws without walls.
Stress2 love_weber_stress(const Simulation& sim);

PrincipalStresses principal_stresses(const Stress2& s);

// The dynamic stress (manual/physics.md, Stresses and measurements): what inertia and damping
// carry,
//   sigma_dyn = -(1 / (A t)) sum_p F_p (x) (x_p - x_c), symmetrised,
// F_p the net force on particle p of the last force evaluation (contacts, walls and every force
// term: m a plus what local damping takes), x_c the centre of the box. It vanishes in static
// equilibrium whatever else pushes the grains (gravity, the pore water). In the double sum over
// particles and their contacts the pair terms cancel, so the walls' contact stress is exactly
//   boundary = love_weber_stress + dynamic_stress + the force terms' moment on the grains
// (force_term_stress without the walls' part). Until 2026-12-25 F_p was the net contact force,
// and the force terms' moment was counted as dynamic: at rest in water whose pressures are not
// quite even (a creeping sample, gravity) it was not 0. Throws without walls.
Stress2 dynamic_stress(const Simulation& sim);

// The force terms' stress (the water's, in a cylinder shear; under gravity, also the weight's):
//   sigma_terms = (1 / (A t)) sum_p T_p (x) (x_p - x_c), symmetrised, + the terms' wall stress,
// T_p every force term's force on particle p in the last force evaluation (the water's G^T u)
// and the terms' wall stress their force on each pair of walls (the water's pressure times the
// wall's length) per area, as in pair_total_stress - pair_stress. For a uniform pressure u it is
// u on the diagonal. So every row satisfies
//   total = love_weber_stress + force_term_stress + dynamic_stress,
// total the walls' total stress (pair_total_stress, the contacts and the water): the grains'
// effective stress, the water's and the dynamic one. Throws without walls.
Stress2 force_term_stress(const Simulation& sim);

// The total stress on the walls, diag(pair_total_stress of x, of y): contacts plus the force
// terms' forces on the walls (the pore water).
Stress2 total_boundary_stress(const Simulation& sim);

// How far from quasi-static: |sigma_dyn| / p, |s| = sqrt((sxx^2 + syy^2 + 2 sxy^2) / 2) (the
// magnitude of an isotropic stress), p the Love-Weber mean stress; 0 when p <= 0.
double dynamic_stress_ratio(const Simulation& sim);

// The boundary stress: diag(wxx, wyy), the mean compressive stress of each pair of walls (the
// walls are straight and do not rotate; tangential wall forces are not part of it).
Stress2 boundary_stress(const Simulation& sim);

// p = (s1 + s3) / 2 and q = s1 - s3 of a stress (2D invariants, manual/physics.md, Conventions).
double mean_stress(const Stress2& s);
double deviator_stress(const Stress2& s);
// p' of the particles: mean_stress(love_weber_stress(sim)), what the thermo keyword `p` shows and
// the shear's inertial cap reads.
double particle_mean_stress(const Simulation& sim);

// e = (A - As) / As with A the area inside the walls. Throws without walls or particles.
double void_ratio(const Simulation& sim);

// Strains from the start of the current (or last) shear, contraction positive; 0 before any.
struct LabStrains {
  double axial = 0.0;       // ea = (H0 - H) / H0
  double lateral = 0.0;     // el = (W0 - W) / W0
  double volumetric = 0.0;  // ev = (A0 - A) / A0
};
LabStrains lab_strains(const Simulation& sim);

// Rothenburg-Bathurst contact-normal anisotropy a of E(theta) = (1 + a cos 2(theta - theta_c))
// / (2 pi) from the fabric tensor F = <n n>: a = 2 sqrt((F11 - F22)^2 + 4 F12^2). 0 for none.
double fabric_anisotropy(const std::vector<Vec2>& normals);
// Of the touching particle-particle contacts.
double contact_fabric_anisotropy(const Simulation& sim);

// I = R d sqrt(rho / p) during a shear (R the axial strain rate in force, lab.axial_rate: the
// shear's rate or less under its inertial cap; d the mean particle size,
// rho the mean particle density, p the Love-Weber mean stress); 0 when not shearing or p <= 0.
double inertial_number(const Simulation& sim);

// Excess pore pressure u. Constant volume: the equivalent u = s3'(start) - s3', s3' the mean
// lateral wall stress of the contacts (total lateral stress taken constant). Cylinder method:
// the storage-weighted (= volume-weighted but for nearly solid pores) mean of u_i - u0 over the
// pores. 0 otherwise.
double excess_pore_pressure(const Simulation& sim);

// The pore water of the cylinder method; zeros without a pore network.
struct PoreWaterReading {
  double umin = 0.0, umax = 0.0;  // smallest and largest u_i - u0 (Pa)
  double pores = 0.0;             // number of pores
  double water = 0.0;             // W = sum_i V_i (1 + u_i / Kw) (m^3)
  double drain_flow = 0.0;        // net flow into the open reservoirs (m^3/s)
  // The cavitated volume (m^3): sum_i Phi_i, or by constant volume t (A - A0) beyond A0.
  double vapour = 0.0;
  double cavitated_fraction = 0.0;  // of the pores, holding vapour (0 by constant volume)
};
PoreWaterReading pore_water(const Simulation& sim);

// The cylinder method's network (fluid/drainage.hpp): the time its pressures take to even out
// (s), the drainage number and the flow pressure at the axial rate in force, the storage-weighted
// standard deviation of its pore pressures (Pa); 0 without a network (and the number and the
// flow pressure 0 when not shearing).
double equalisation_time(const Simulation& sim);
double drainage_number(const Simulation& sim);
double flow_pressure(const Simulation& sim);
double pore_pressure_spread(const Simulation& sim);

// Mean total stress on the walls, (wall stress of contacts and water, averaged over the four
// walls by pairs) = (sxx_total + syy_total) / 2 (Pa).
double total_mean_stress(const Simulation& sim);

}  // namespace polydem

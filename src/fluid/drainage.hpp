#pragma once
// How fast the pore network evens out its pressures, against how fast a shear loads it: the
// drainage number of the cylinder method (manual/physics.md, The drainage number).
//
// Between remeshes, a network with its grains at rest follows
//   (S_i / Kw) du_i/dt = - sum_j C_ij (u_i - u_j)      (M u' = - L u),
// M = diag(S_i / Kw), L the pipes' weighted graph Laplacian (the drains' pipes left out: the
// sample's own equalisation, as in a sealed sample). A pressure pattern phi of the generalised
// problem L phi = lambda M phi decays as exp(-lambda t); the uniform pressure
// (lambda = 0) never decays, and the slowest pattern that does, lambda_2, sets the time the
// network takes to even out: t_eq = 1 / lambda_2.
//
// lambda_2 comes from inverse iteration on (L + sigma M) from the sample's slowest smooth
// pattern, cos(pi (x - x0) / W) or cos(pi (y - y0) / H) over the pore centres, whichever has the
// smaller Rayleigh quotient R(phi) = phi^T L phi / phi^T M phi, kept M-orthogonal to the uniform
// pressure, until R settles to 1e-12 (a few iterations: the ratio lambda_2 / lambda_3). R is never
// below lambda_2, so t_eq = 1 / R is the time of the slowest pattern or a little less. On a
// uniform chain or grid the pattern is the closed form's cosine.
#include <limits>
#include <vector>

#include "core/vec2.hpp"
#include "fluid/pressure_solver.hpp"

namespace polydem {

class PoreNetwork;
struct Particles;
struct Walls;

struct EqualisationMode {
  double rate = 0.0;          // lambda (1/s): the pattern decays as exp(-rate t)
  std::vector<double> shape;  // the pattern per pore, M-orthogonal to uniform, max |phi_i| = 1
  double time() const { return rate > 0.0 ? 1.0 / rate : std::numeric_limits<double>::infinity(); }
};

constexpr int kEqualisationIterations = 100;

// storage: S_i (m^3); kw (Pa); centres: the pores' centroids (m).
EqualisationMode slowest_equalisation(const FlowLinks& links, const std::vector<double>& storage,
                                      double kw, const std::vector<Vec2>& centres,
                                      int iterations = kEqualisationIterations);
EqualisationMode slowest_equalisation(const PoreNetwork& network, const Particles& particles,
                                      const Walls& walls, int iterations = kEqualisationIterations);

// The storage-weighted standard deviation of the pore pressures, Pa (0 for fewer than two pores).
double pressure_spread(const PoreNetwork& network);

// The drainage number: t_eq over the time the shear takes to reach 1% axial strain at `rate`
// (1/s), t_eq R / 0.01; 0 for a rate of 0.
double drainage_number(double equalisation_time, double rate);

// The flow pressure u_flow = Kw |R| t_eq (Pa): the pressure difference across the sample that a
// sample-wide pattern of volumetric strain at the axial rate R builds up against the pipes
// (t_eq is proportional to 1 / Kw, so u_flow is the pipes' and the rate's alone). The pores stay
// even, as the constant-volume method assumes, when u_flow is small against the effective stress
// (manual/commands/undrained.md, The drainage number: the measured gap to constant volume).
double flow_pressure(double equalisation_time, double kw, double rate);

}  // namespace polydem

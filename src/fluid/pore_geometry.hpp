#pragma once
// Network geometry of the pores (manual/physics.md, Void volumes): exact void volumes, their
// gradient with respect to the grains' and walls' coordinates, pore centres and pipe conductances.
//
// Void volume of pore i (triangle T_i, slab thickness t):
//   V_i = t * (area(T_i) - sum over all polygons P of area(P clipped to T_i)
//                        - sum over the wall edges e of T_i of area(P clipped to S_e)),
// every polygon that reaches into the triangle, not only its three particles, and for a pore on
// a wall the grains' parts beyond its wall edge: S_e is the strip beyond edge e between the
// outward perpendiculars at its two wall points (at a corner the diagonal, where the strips of
// the two walls meet), so that the strips cover everything beyond the walls once. Every grain's
// whole area is then solid of the pores, and sum_i V_i = t (W H - sum_P area(P)), the void of
// the void ratio. Overlapping particles (the contacts of the penalty model) have their common
// area subtracted twice, as the solid area of the void ratio counts it twice. Both are what the
// pressure forces need: the pressure acts on each grain's whole outline, closed also where the
// grain presses into a wall or a neighbour, so that a uniform pressure pushes no grain (not
// into its neighbours along the overlap, nor into a wall: with only its part inside the walls
// wetted it would be pushed into the wall with u t times its chord on the wall line, which the
// wall's contacts would carry as effective stress), and pushes each wall with u t times its
// whole length. V_i can be zero or negative where overlapping grains fill a triangle
// (fluid/pore_network.hpp says how the water is kept there).
//
// Volume gradient (the rate form): the coordinates are q = (x_p, y_p, theta_p) of every particle
// and the four wall positions. The triangle's vertices move with their particle's centroid or
// with the walls, so V_i(q) changes through two boundaries:
//  - the particle boundary inside T_i (a_k -> b_k counter-clockwise, centroid c):
//      dV_i/dx_p = t perp(D), D = sum_k (b_k - a_k)         (the chord vector)
//      dV_i/dtheta_p = t M,   M = sum_k (|b_k - c|^2 - |a_k - c|^2) / 2
//  - the void part of the triangle's edges, which sweep void as their vertices move: for edge
//    e = (X_a -> X_b), outward normal integral N_e = rot_-90(X_b - X_a), velocity linear along it,
//      dV_i/dX_a += t N_e (1/2 - sum_P int_P (1 - s) ds),  dV_i/dX_b += t N_e (1/2 - sum_P int_P s
//      ds)
//    over the parameter intervals [s0, s1] of the edge inside each polygon P. A wall edge sweeps
//    no solid (what it moves across is in T_i on one side and in S_e on the other): only its
//    1/2 terms;
//  - the particle boundary beyond a wall edge, inside S_e, as inside T_i above;
//  - the strip's two sides, which move with their wall points: for the side from X_a outwards,
//    dV_i/dX_a -= t N_side (the fraction of the side inside polygons), likewise at X_b.
// G = dV/dq is the exact derivative of the exact V above (no approximation); manual/physics.md
// (Rate form and forces) writes dV/dt = -B v with B = -G. The pressure forces are G^T u
// (fluid/pore_forces.hpp): the water's power u . dV/dt equals the work rate on grains and walls,
// and a uniform u gives no force on a particle the pores surround (sum_i V_i is the void inside the
// walls, which moving a particle inside does not change). The edge terms carry the pressure drop
// between neighbouring pores to the grains at the throat: with them the grains feel the whole
// seepage force, -grad(u) times the total (not only the solid) area.
#include <vector>

#include "boundary/walls.hpp"
#include "core/particles.hpp"
#include "fluid/pore_mesh.hpp"

namespace polydem {

// Floor of a pore's storage coefficient S_i = max(V_i, F_i), as a fraction of its triangle's area
// times t (fluid/pore_network.hpp): a pore whose void falls below it (overlapping grains fill it,
// or a sliver triangle) keeps this much compressibility, so that the pressure equations stay
// positive definite and no NaN appears. It changes no volume: the water balance uses V itself.
constexpr double kMinVoidFraction = 1e-6;

// dV_i/dq, sparse: one row per pore, one entry per particle that reaches into the pore or is one
// of its vertices, plus the walls that carry one of its vertices. Kept by rows only: the rates
// gather along a row, the forces scatter along the rows in pore order, so that each particle's
// force is a sum in pore order whatever the storage order. One copy: with the factor, the rows
// are the largest arrays the network reads every step (6,169 entries, 173 KB at 2,142 pores of
// 1,000 grains), and all of it competes with the contacts for the second-level cache (README).
struct VolumeGradient {
  // Rows: pore i has entries row_begin[i] .. row_begin[i + 1].
  std::vector<int> row_begin{0};
  std::vector<int> particle;       // storage index
  std::vector<Vec2> d_position;    // dV_i/dx_p, m^3 / m
  std::vector<double> d_angle;     // dV_i/dtheta_p, m^3 / rad
  std::vector<int> wall_begin{0};  // pore i: wall entries wall_begin[i] .. wall_begin[i + 1]
  std::vector<int> wall_side;
  std::vector<double> d_wall;  // dV_i/d(wall position), m^3 / m
  // The pore of each wall entry (wall_pore[k] = i for wall_begin[i] <= k < wall_begin[i + 1]),
  // so that the step's loops take the walls (297 of 2,142 rows on 1,000 grains) in a loop of
  // their own rather than test every row for them (index_wall_entries).
  std::vector<int> wall_pore;

  std::size_t pore_count() const { return row_begin.size() - 1; }
};

// The particle-major view of the rows, for the work done at a remesh (the wall-cut grains, the
// stiffness of a particle): particle p has begin[p] .. begin[p + 1], in pore order; pore[k] is
// the row and entry[k] the index of the entry in the rows' arrays.
struct GradientColumns {
  std::vector<int> begin;
  std::vector<int> pore;
  std::vector<int> entry;
};

struct PoreGeometry {
  std::vector<double> triangle_area;  // m^2
  std::vector<double> void_volume;    // V_i, m^3 (t * (triangle - clipped solid); may be <= 0)
  VolumeGradient gradient;
};

// Exact volumes and their gradient at the current positions and angles (world outlines as in
// particles.world_vertices). A triangle of zero or negative orientation gets volume 0 and no
// gradient. Broad phase: the particles are binned by centroid (cells of twice the largest
// bounding radius), a triangle tests the particles whose bounding box meets its own.
PoreGeometry compute_pore_geometry(const PoreMesh& mesh, const std::vector<Vec2>& vertex_positions,
                                   const Particles& particles, const Walls& walls,
                                   double thickness);

// Sets g.wall_pore from g.wall_begin.
void index_wall_entries(VolumeGradient& g);

// The columns of g, for `particles` particles.
GradientColumns gradient_columns(const VolumeGradient& g, std::size_t particles);

// After Particles::permute(order): new particle indices. The rows keep their order, so every
// particle's sums stay the same.
void relabel_particles(VolumeGradient& g, const std::vector<int>& order);

// Pore centre: the mean of the triangle's three vertices (always inside the triangle).
Vec2 pore_centre(const PoreMesh& mesh, const std::vector<Vec2>& vertex_positions, std::size_t pore);

// The pipes between two pores are one per kPipeSpacingAlongThickness of slab (1 m: the reference
// study's one pipe in its slab of 1 m), so a slab of thickness t has t / (1 m) of them in
// parallel: conductance and pore volumes both scale with t, and the drainage of a sample does not
// depend on its thickness (before 2026-12-25 one pipe whatever t: at t = 0.1 the pores drained ten
// times faster). At t = 1 m the conductance is the same number as before, to the bit.
constexpr double kPipeSpacingAlongThickness = 1.0;  // m

// Poiseuille conductance of the pipes between two pores at distance L in a slab of thickness t:
// C = (t / 1 m) pi d^4 / (128 mu L) (m^3/(Pa s)).
double pipe_conductance(double diameter, double viscosity, double length, double thickness);

// Pipe lengths: distance between the two pore centres; for a wall face, from the pore centre to
// the wall line. Both floored at kMinPipeLength * spacing, so that a sliver pore (centres nearly
// coincident) gives a large but finite conductance.
constexpr double kMinPipeLength = 0.05;
std::vector<double> pipe_lengths(const PoreMesh& mesh, const std::vector<Vec2>& vertex_positions);
std::vector<double> wall_face_lengths(const PoreMesh& mesh,
                                      const std::vector<Vec2>& vertex_positions,
                                      const Walls& walls);

}  // namespace polydem

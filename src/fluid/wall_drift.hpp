#pragma once
// The part of the rate form's error that does not average out: the total void.
//
// The rate form V += dt G qdot (fluid/pore_network.hpp) is exact to first order in the
// displacement since the last remesh. Its second-order error moves water between neighbouring
// pores, but in the sum over all pores only one term is left, because
//   sum_i V_i = t (W H - sum_p area(P))
// (every grain's whole area is solid of the pores, its part beyond a wall of the wall pores:
// fluid/pore_geometry.hpp), and the grains' areas do not change: the box area W H, bilinear in
// the wall positions, whose second-order terms are the corner rectangles dW dH. While walls move
// these have one sign: left alone they shift the mean pressure by Kw times their sum at every
// remesh, steadily. WallDrift adds them exactly every step to a pore at each corner: the total
// void of the network is then exact at every step, not only at remeshes.
//
// (Until 2026-12-25 the pores counted only the part of a grain inside the walls, whose area is
// not linear in the grain's and the walls' positions; WallDrift then followed every grain near a
// wall as well.)
#include <array>
#include <vector>

#include "boundary/walls.hpp"
#include "fluid/pore_mesh.hpp"

namespace polydem {

class WallDrift {
public:
  // At a remesh: the wall positions, and the pore at each corner of the box.
  void reset(const PoreMesh& mesh, const Walls& walls, double thickness);

  // Adds to `volume` (one per pore) the exact minus the rate-form change of the total void since
  // the last call.
  void correct(const Walls& walls, std::vector<double>& volume);

  // The state, for restarts.
  std::array<double, kWallCount> walls_at_reset{};
  std::array<int, 4> corner_pore{
      {-1, -1, -1, -1}};  // bottom-left, bottom-right, top-left, top-right
  std::array<double, 4> corner_applied{};
  double thickness = 1.0;
};

}  // namespace polydem

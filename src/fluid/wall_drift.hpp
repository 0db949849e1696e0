#pragma once
// The part of the rate form's error that does not average out: the total void.
//
// The rate form V += dt G qdot (fluid/pore_network.hpp) is exact to first order in the
// displacement since the last remesh. Its second-order error moves water between neighbouring
// pores, but in the sum over all pores only two terms are left, because
//   sum_i V_i = t (W H - sum_p area(P n box))
// and area(P n box) is constant for a grain inside the walls:
//  - the box area W H, bilinear in the wall positions (the corner rectangles dW dH), and
//  - area(P n box) of the grains the walls cut, not linear in their position and angle nor in
//    the wall positions (the chord on the wall line grows as a grain is pushed in).
// While walls push grains these errors have one sign: left alone they shift the mean pressure
// by Kw times their sum at every remesh, steadily. WallDrift computes both terms exactly every
// step, for the grains near the walls, and adds the difference to the pores at the walls: the
// total void of the network is then exact at every step, not only at remeshes.
//
// Each grain within kReach * spacing (plus its radius) of a wall at the remesh is followed; its
// correction goes to the pore of the wall face nearest its centroid. A grain that was not
// followed and comes within its radius of a wall makes `correct` return true (remesh).
#include <array>
#include <vector>

#include "boundary/walls.hpp"
#include "core/particles.hpp"
#include "fluid/pore_geometry.hpp"
#include "fluid/pore_mesh.hpp"

namespace polydem {

class WallDrift {
public:
  static constexpr double kReach = 0.5;

  // At a remesh: the followed grains, their exact areas inside the walls and the first-order
  // change the rate form will give them (from the columns of G), the wall positions.
  void reset(const PoreMesh& mesh, const std::vector<Vec2>& vertex_positions,
             const VolumeGradient& gradient, const Particles& particles, const Walls& walls,
             double thickness);

  // Adds to `volume` (one per pore) the exact minus the rate-form change of the total void since
  // the last call. Returns true when a grain not followed has reached a wall.
  bool correct(const Particles& particles, const Walls& walls, std::vector<double>& volume);

  void relabel_particles(const std::vector<int>& order);

  // The state, for restarts (particles by storage index; the caller maps them to ids).
  struct Grain {
    int particle = -1;
    int pore = -1;
    double area = 0.0;                        // area of the polygon (m^2)
    double inside = 0.0;                      // area inside the walls at the reset
    Vec2 d_position;                          // d(inside)/dx at the reset (m)
    double d_angle = 0.0;                     // d(inside)/dtheta (m^2)
    std::array<double, kWallCount> d_wall{};  // d(inside)/d(wall position) (m)
    Vec2 position;
    double angle = 0.0;
    double applied = 0.0;  // volume correction added so far (m^3)
  };
  std::vector<Grain> grains;
  std::array<double, kWallCount> walls_at_reset{};
  std::array<int, 4> corner_pore{
      {-1, -1, -1, -1}};  // bottom-left, bottom-right, top-left, top-right
  std::array<double, 4> corner_applied{};
  std::vector<char> followed;  // per storage index
  double thickness = 1.0;
};

// Length of the segment a-b inside the convex counter-clockwise polygon (n vertices).
double segment_length_inside(const Vec2* polygon, int n, Vec2 a, Vec2 b);

}  // namespace polydem

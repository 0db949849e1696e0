#pragma once
// Damping of the particle motion, and the velocity field it is measured against.
//
// In a laboratory test the walls impose a homogeneous deformation: a particle at x that follows
// it moves at v_field(x) = v_c + L (x - x_c), L = diag(rate_x, rate_y) the walls' strain rates
// and x_c, v_c the box centre and its velocity. Damping that acts on the absolute velocity
// opposes that imposed motion: Cundall's local damping -alpha |F| sign(v) then has a non-zero
// mean wherever the field dominates the sign of v (most of the sample), so the damping forces
// carry part of the load, and the stress inside (Love-Weber) falls short of the stress on the
// walls by their moment about the centre, which grows with the rate and the sample size
// (manual/physics.md, Damping). Measured against the field, the damping acts on the fluctuations
// only, as in codes with a deforming periodic cell. The absolute form stays for dynamic problems
// (`contact ... velocity absolute`).
#include <cmath>

#include "core/vec2.hpp"

namespace polydem {

// What the damping measures a particle's velocity against.
enum class DampingFrame {
  Relative,  // the homogeneous field the walls impose (zero without moving walls)
  Absolute,  // rest
};

// The homogeneous velocity field v_c + diag(rate_x, rate_y) (x - x_c). Default: at rest.
struct VelocityField {
  Vec2 centre;
  Vec2 centre_velocity;
  double rate_x = 0.0;  // 1/s
  double rate_y = 0.0;
  Vec2 at(Vec2 x) const {
    return {centre_velocity.x + rate_x * (x.x - centre.x),
            centre_velocity.y + rate_y * (x.y - centre.y)};
  }
  // The field's velocity of a point at a relative to one at b.
  Vec2 difference(Vec2 a, Vec2 b) const { return {rate_x * (a.x - b.x), rate_y * (a.y - b.y)}; }
  bool at_rest() const {
    return rate_x == 0.0 && rate_y == 0.0 && centre_velocity.x == 0.0 && centre_velocity.y == 0.0;
  }
};

// Cundall's local non-viscous damping (PFC): -alpha |F| sign(v) per degree of freedom, added to
// (force, torque); v is the velocity the damping sees (absolute or relative to the field).
inline void add_local_damping(double alpha, Vec2 v, double omega, Vec2& force, double& torque) {
  force.x -= alpha * std::fabs(force.x) * ((v.x > 0) - (v.x < 0));
  force.y -= alpha * std::fabs(force.y) * ((v.y > 0) - (v.y < 0));
  torque -= alpha * std::fabs(torque) * ((omega > 0) - (omega < 0));
}

}  // namespace polydem

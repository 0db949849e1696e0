#pragma once
// The stress-force-fabric description of Rothenburg & Bathurst (1989, Geotechnique 39(4)) in 2D:
// the contacts' orientations theta and forces are fitted by second-order Fourier series,
//   E(theta)    = (1 + a_c cos 2(theta - theta_c)) / (2 pi)   contact-normal density
//   fn(theta)   = f0 (1 + a_n cos 2(theta - theta_n))          mean normal force
//   ft(theta)   = -f0 a_t sin 2(theta - theta_t)               mean tangential force
// the tangential force along t = (-sin theta, cos theta) of the normal n = (cos theta, sin theta).
// With the branch vectors along n and of one length, and the three directions coaxial, the stress
// sigma = (Nc l / V) int f n E dtheta gives (manual/physics.md, Fabric)
//   (s1 - s3) / (s1 + s3) = (a_c + a_n + a_t) / (2 + a_c a_n),
// so with polydem's p = (s1 + s3)/2 and q = s1 - s3:  q/p = 2 (a_c + a_n + a_t) / (2 + a_c a_n),
// = a_c + a_n + a_t to first order (not half of it: that is (s1 - s3)/(s1 + s3)).
#include <vector>

#include "core/vec2.hpp"

namespace polydem {

class Simulation;

// One contact: its normal (any length; only its direction counts), the normal force (compression
// positive) and the tangential force along perp(normal) = (-n.y, n.x) on the same particle.
struct ContactSample {
  Vec2 normal;
  double fn = 0.0;
  double ft = 0.0;
};

// The anisotropies (dimensionless, >= 0) and their directions (radians in [0, pi), from +x).
struct Fabric {
  double ac = 0.0, an = 0.0, at = 0.0;
  double theta_c = 0.0, theta_n = 0.0, theta_t = 0.0;
};

// The discrete estimators: a_c e^{2i theta_c} = 2 <e^{2i theta}> (the fabric tensor's
// 2 sqrt((F11 - F22)^2 + 4 F12^2)); then, each contact weighted by 1 / (2 pi E(theta)) of that fit
// so that sums over contacts become averages over directions,
//   f0 = <w fn>,  f0 a_n e^{2i theta_n} = 2 <w fn e^{2i theta}>,
//   f0 a_t e^{2i theta_t} = 2 <w ft i e^{2i theta}>.
// 2 pi E is floored at 0.05 (a fabric with a_c near 1 is beyond the second-order fit). All zero
// for no contacts or no normal force.
Fabric rothenburg_bathurst(const std::vector<ContactSample>& contacts);

// Of the touching particle-particle contacts of the last force evaluation (walls not counted).
Fabric contact_fabric(const Simulation& sim);

}  // namespace polydem

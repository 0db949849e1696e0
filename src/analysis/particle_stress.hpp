#pragma once
// Per-particle stress: the Love-Weber average over one particle (Love 1927; Weber 1966; see
// manual/physics.md, Stresses and measurements),
//     sigma = -(1 / (A_p t)) sum_c sym( f_c (x) (x_c - x_p) ),
// with f_c the force that contact c exerts on the particle, x_c its force point, x_p the
// centroid, A_p t the particle volume; sym(T) = (T + T^T) / 2. The minus sign makes compression
// positive (geomechanics, manual/physics.md, Conventions): two forces pushing into the particle
// give a positive sigma along their line. The sum runs over particle-particle contacts and wall
// contacts; body forces (gravity) are not contact forces and are left out. Read-only.
#include <cstddef>
#include <vector>

#include "core/vec2.hpp"

namespace polydem {

class Simulation;

// Symmetric 2D stress tensor (Pa), compression positive.
struct StressTensor {
  double xx = 0.0;
  double yy = 0.0;
  double xy = 0.0;
  // p = (s1 + s3) / 2 = (xx + yy) / 2 and q = s1 - s3 (manual/physics.md, Conventions).
  double mean() const;
  double deviator() const;
};

// One contact force acting on one particle.
struct ParticleContactForce {
  Vec2 force;  // on the particle (N)
  Vec2 point;  // force point (m)
};

// The Love-Weber stress of one particle from its contact forces; volume = A_p t (m^3 > 0).
StressTensor love_weber_stress(Vec2 centroid, double volume, const ParticleContactForce* contacts,
                               std::size_t count);

// Stress of every particle, in particle order. Particle-particle contacts come from the last
// force evaluation (sim.contacts()); wall contacts are evaluated read-only at the current
// configuration with the stored tangential history (see particle_stress.cpp).
std::vector<StressTensor> particle_stresses(const Simulation& sim);

// Touching particle-particle contacts of every particle (walls not counted, so that the mean
// over particles is the thermo keyword cn = 2 C / N).
std::vector<int> particle_coordination(const Simulation& sim);

}  // namespace polydem

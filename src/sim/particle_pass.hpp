#pragma once
// The particle phase of a step, for a range of particles: each particle's net force (the force
// terms that come before the contacts, such as gravity, its pair forces, its wall contacts, and
// the force terms that come after them, such as the pore pressure: sim/force_term.hpp), then,
// in a stepping pass, damping, kick, drift and the new outline, and the blow-up check. The sum
// of a particle reads only the pair slots of the last pair evaluation and its own state, so
// particles can be moved as soon as their sum is known, and disjoint ranges can run on
// different threads with results independent of the split.
#include <cstddef>
#include <vector>

#include "boundary/boundary.hpp"
#include "core/particles.hpp"
#include "core/shape.hpp"
#include "physics/contact_law.hpp"
#include "physics/contacts.hpp"
#include "physics/damping.hpp"
#include "physics/material.hpp"

namespace polydem {

// What a force evaluation does besides computing forces.
enum class ForceMode {
  Measure,  // forces at the current state; the tangential springs are not advanced and nothing
            // moves (run setup, `run 0`): the state is left as it was
  Step,     // one time step: springs advanced, particles damped, kicked, drifted, re-outlined
};

// Forces on particles from outside the contact model (the force terms'), per storage index;
// null: none.
struct ExternalForces {
  const Vec2* force = nullptr;
  const double* torque = nullptr;
};

// Everything the particle phase reads besides the particles and the pair slots.
struct ParticleTerms {
  const std::vector<Shape>& shapes;
  const std::vector<Material>& materials;
  const ContactSettings& contact;
  const Boundary& box;
  VelocityField field;  // box.imposed_field() (damping in the relative frame)
  // The force terms' forces, added first and last: f = before + pairs + walls + after.
  ExternalForces before;
  ExternalForces after;
  // Stepping, per storage index (null: not recorded): the kinetic energy of the motion relative
  // to `field` after the kick where the kick reversed that motion and grew it
  // (m v_old . v_new + I w_old w_new < 0 and the energy rose), else 0: the signature of a step
  // beyond the stability limit, whose modes flip sign and grow every step (sim/motion_guard.hpp).
  double* reversed = nullptr;
};

// What a range of particles found.
struct ParticlePassResult {
  WallForceStats walls;                    // deepest wall overlap (first on a tie)
  std::vector<WallContact> wall_contacts;  // in particle order
  long too_fast = -1;  // the particle with the smallest id that moved more than r/2 in the step
};

// The particle phase for particles first <= i < last. Writes p.force and p.torque (the net
// force before damping), and in ForceMode::Step the motion of each particle and its four wall
// histories. `result.wall_contacts` is cleared first. Box is the type of terms.box: Walls, whose
// contact calls the compiler then inlines (the pass asks every particle), or any Boundary.
template <class Box>
void particle_pass(Particles& p, const ContactList& contacts, const ParticleTerms& terms,
                   double* wall_histories, double dt, ForceMode mode, long first, long last,
                   ParticlePassResult& result);

}  // namespace polydem

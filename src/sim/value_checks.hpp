#pragma once
// The ranges of the values of the model and the state, checked in one place whatever sets them:
// the deck commands (material, walls, set, create_particles, ...), the Simulation API and
// read_restart. A check returns the problem, if any: the quantity, by the name it has in a
// restart file (manual/formats.md; the deck keyword where there is one), and what is wrong
// ("kn of material 'sand' must be positive and finite (got 0)"). A command throws the message;
// read_restart adds the file and the dataset.
#include <array>
#include <optional>
#include <string>

#include "boundary/walls.hpp"
#include "core/vec2.hpp"
#include "physics/contact_law.hpp"
#include "physics/material.hpp"

namespace polydem {

struct ValueProblem {
  std::string field;    // "kn", "position", ...
  std::string message;  // says which item and what is wrong, with the value
};
using ValueCheck = std::optional<ValueProblem>;

// Throws polydem::Error with the problem's message.
void throw_if(const ValueCheck& check);

// "1e+300", "nan", "inf": a value as printed in messages.
std::string value_text(double value);

// density > 0, kn > 0, ks >= 0, friction >= 0, all finite.
ValueCheck check_material(const Material& m);
// local_alpha, viscous_zeta and tangential_zeta in [0, 1) (tangential_zeta may also be
// kSameAsNormal); friction_override finite (negative: none).
ValueCheck check_contact_settings(const ContactSettings& c);
// Finite positions (left, right, bottom, top) with X0 < X1, Y0 < Y1 and a finite width and
// height.
ValueCheck check_wall_box(const std::array<double, kWallCount>& position);
// The walls' kn, ks, friction: negative takes the material's value; kn 0 is refused (the
// walls would hold nothing), and each given value is finite (kn > 0, ks and friction >= 0).
ValueCheck check_wall_properties(const Walls& walls);
// Bounds on a particle's state that keep what is computed from it finite and accurate: a speed
// and a spin far beyond any grain's (the speed of light; a 0.1 mm grain whose rim moves at the
// speed of sound in quartz spins at 1e8 rad/s), so that the kinetic energy and the momentum stay
// finite numbers (`set vx 1e200` printed ke inf), and an angle whose sine is still exact to 1e-7
// (1e300 rad has no meaningful sine).
constexpr double kMaxParticleSpeed = 3e8;  // m/s, each component
constexpr double kMaxParticleSpin = 1e12;  // rad/s
constexpr double kMaxParticleAngle = 1e9;  // rad
// A particle at x with angle `angle`: finite, |angle| <= kMaxParticleAngle, and its centroid
// inside the box when there is one (as `walls` requires of the particles already there).
ValueCheck check_particle_placement(const Boundary& box, Vec2 x, double angle, long id);
// The mass and moment of inertia a particle gets (density * area * thickness, density * polar
// moment * thickness): positive and finite (extreme densities or sizes overflow or vanish).
ValueCheck check_particle_inertia(double mass, double inertia, long id);
// Velocity components within kMaxParticleSpeed and spin within kMaxParticleSpin.
ValueCheck check_particle_motion(Vec2 velocity, double omega, long id);
// thickness > 0 and finite; gravity finite.
ValueCheck check_thickness(double thickness);
ValueCheck check_gravity(Vec2 gravity);
// Automatic: safety in (0, 1]; fixed: a positive, finite step.
ValueCheck check_timestep_settings(bool automatic, double safety, double fixed);

}  // namespace polydem

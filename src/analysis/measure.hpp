#pragma once
// Measurements of the state: read-only functions of the Simulation.
#include <cstddef>

#include "core/vec2.hpp"

namespace polydem {

class Simulation;

// Translational plus rotational kinetic energy (J, for the slab of thickness t).
double kinetic_energy(const Simulation& sim);
Vec2 momentum(const Simulation& sim);
// Particle-particle contacts with positive overlap.
std::size_t contact_count(const Simulation& sim);
// 2 * contacts / particles (particle-particle contacts; walls not counted).
double coordination_number(const Simulation& sim);
// mean |net force on a particle| / mean |contact force|; 0 without contacts.
double unbalanced_force_ratio(const Simulation& sim);

}  // namespace polydem

#pragma once
// Guards on the motion of the walls and particles (blow-up detection), around the step loop:
// a wall may not travel further in one step than a small fraction of the particle size (the
// particles could not follow it: a shear at rate 1e9 /s crossed its walls in one step and
// reported an axial strain of 416), the walls may never cross, and a particle that moves too
// far in one step is reported with the time step that made it.
#include <cstddef>
#include <string>

namespace polydem {

class Boundary;
class Simulation;

// Largest travel of a wall in one time step, as a fraction of the mean particle size d.
constexpr double kMaxWallStepFraction = 0.05;

// Throws polydem::Error when a wall moving at `speed` (m/s) travels more than
// kMaxWallStepFraction * d in one step of dt; `cause` names what sets the speed, with its
// value ("rate 1e+09 /s"), and `remedy` what to lower ("the rate").
void check_wall_step(const Simulation& sim, double speed, double dt, const std::string& cause,
                     const std::string& remedy);

// The walls still make a box: a finite, positive width and height. Throws polydem::Error
// naming the step otherwise. O(1): called after every step.
void check_boundary_apart(const Boundary& box, long step);

// The overlap-depth guard of the step loop on the state the last step of a run left (the loop
// checks each state when it computes its forces, which the final state never gets): throws
// polydem::Error when two particles, or a particle and a wall, overlap deeper than
// sim.max_depth_ratio_allowed() of the (smaller) bounding radius. Changes nothing: forces and
// contacts stay those of the last step, as the writers saw them.
void check_final_overlaps(const Simulation& sim);

// The blow-up message for particle i (storage index), which moved more than half its radius in
// the last step: its velocity and spin, and the time step against the critical estimate.
std::string too_fast_message(const Simulation& sim, std::size_t i);

}  // namespace polydem

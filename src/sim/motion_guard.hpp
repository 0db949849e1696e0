#pragma once
// Guards on the motion of the walls and particles (blow-up detection), around the step loop:
// a wall may not travel further in one step than a small fraction of the particle size (the
// particles could not follow it: a shear at rate 1e9 /s crossed its walls in one step and
// reported an axial strain of 416), the walls may never cross, and a particle that moves too
// far in one step is reported with the time step that made it.
#include <array>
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

// The unstable-step guard (manual/commands/timestep.md, The unstable-step guard). Beyond its
// stability limit central differences amplify a mode by a real factor z < -1 every step: the
// grains it moves reverse their motion at every kick and gain energy. Within the limit a
// reversal needs a kick larger than the motion, which a resolved motion gets only at its
// turning points. The guard counts, each step, the grains whose motion relative to the imposed
// field the kick reversed and grew (sim/particle_pass.hpp), and stops the run when over the
// last kWindow steps they were on average more than kGrainFraction of the grains and their
// kinetic energy more than kEnergyFloor of the contacts' elastic energy (so that round-off
// jitter of a sample at rest, whose kicks are all reversals, stays silent). Measured on a dense
// 300-grain sample sheared drained (viscous 0.3; limit dt = 0.33 dtcrit): at 0.9 of the limit
// the window's mean stays below 0.07 of the grains, just past it (1.03) it reaches 0.32 within
// 31 steps. The window starts empty at every run; it only reads the state.
class UnstableStepGuard {
public:
  static constexpr int kWindow = 20;
  static constexpr double kGrainFraction = 0.15;
  static constexpr double kEnergyFloor = 1e-3;
  void reset();
  // One step's count of reversed and grown grains and their kinetic energy (J); throws
  // polydem::Error naming the step when the window says the step is unstable.
  void observe(const Simulation& sim, long reversed, double reversed_energy);

private:
  std::array<long, kWindow> counts_{};
  std::array<double, kWindow> energies_{};
  int filled_ = 0;
  int next_ = 0;
};

// The elastic energy of the touching pairs, sum |Fn| delta / 2 (for the normal springs alone
// exact under the depth law, kn delta^2 / 2, and the area and energy laws' W(A), A = delta chord;
// Fn here includes the dashpot's part, enough for a floor).
double contact_elastic_energy(const Simulation& sim);

// The blow-up message for particle i (storage index), which moved more than half its radius in
// the last step: its velocity and spin, and the time step against the critical estimate.
std::string too_fast_message(const Simulation& sim, std::size_t i);

}  // namespace polydem

#pragma once
// Stress servo of a wall pair (PFC style, manual/physics.md, Wall servo): the two walls of a pair
// (left/right or bottom/top) move symmetrically, so the sample stays centred, at the outward speed
//   v = G (sigma_measured - sigma_target),   G = alpha * L * t / (kn * Nc * dt),
// where sigma_measured is the mean compressive stress of the two walls, L the wall length, t
// the thickness, kn the contact normal stiffness (N/m), Nc the contacts on the pair (at least
// 1) and dt the time step. A wall with contacts of total stiffness kn Nc that moves by v dt
// changes its stress by kn Nc v dt / (L t) = alpha (sigma_measured - sigma_target): alpha < 1
// removes that fraction of the error per step, without overshoot, if the wall contacts were
// the only compliance. Nc is the contact count per wall (the mean of the pair, rounded up):
// the sample behind the wall contacts is much softer than kn Nc, so the real correction per
// step is well below alpha.
// The speed is then clamped to [-max_speed, max_speed] whatever the gain: the cap is a hard
// bound on how far a wall moves in one step (max_speed * dt).
//
// A contact with a normal dashpot c (viscous damping) answers a change of wall speed at once:
// its force changes by c dv in the same step, on top of the spring's kn dv dt. A servo on the
// whole wall force must then take G = alpha * L * t / (Nc (kn dt + c)) to stay stable (with the
// springs' gain the dashpot feeds back alpha c / (kn dt) of the speed each step, and c is
// several times kn dt at zeta = 0.3 and the automatic time step), and a gain that much smaller
// leaves errors as many times larger whenever the grains behind the wall move (v / G). So with
// dashpots (`dashpots`), the proportional part acts on the springs' part of the wall stress,
// which a wall's speed changes only through the overlaps (Walls::spring_stress), with the
// springs' gain; the integral part acts on the whole stress and brings it to the target on
// average. Drained shears to 3% at 1/s with viscous 0.3 on four 200-grain packings (the sample
// of tests/sim/test_stress_agreement.cpp consolidated with four servo speed caps), every 5th
// step, 2026-12-16: rms deviation of the lateral wall stress from sigma3 0.46-0.94% with the
// whole-force servo, 0.24-0.32% with this one; the largest 2.5, 5.2, 5.9, 10.8% against 1.1,
// 1.8, 2.5, 5.3% (the last during a slip event that drops q by 18% in 200 steps).
//
// Integral action (optional): a proportional servo needs a standing error to keep a wall
// moving, (required speed) / G, which is large where G is small (a soft sample behind stiff
// contacts): the lateral wall of a drained shear, which must keep moving as the sample dilates,
// then runs above sigma3. With `integral_steps` = n > 0 the speed is G (e + I), I = sum of past
// errors of the whole wall stress / n (a stress; the integral time is n steps),
// which removes the standing error in about n steps. I is not advanced while the speed is
// capped (anti-windup).
#include <array>

#include "boundary/boundary.hpp"

namespace polydem {

// Default cap on a servo wall's travel per step, as a fraction of the mean particle size.
constexpr double kDefaultServoStepFraction = 2e-4;
constexpr double kDefaultServoAlpha = 0.5;

// G in (m/s)/Pa; water is the stiffness the pore water adds against the wall's motion (N/m,
// >= 0: the cylinder method, whose water makes the sample far stiffer in volume than its
// skeleton), so that G = alpha * L * t / (Nc kn dt + k_water dt). Throws polydem::Error for a
// non-positive stiffness, length, thickness or step.
double servo_gain(double alpha, double wall_length, double thickness, double kn, int contacts,
                  double dt, double water = 0.0);

// Outward speed of each wall (m/s; negative: into the sample), clamped to +-max_speed.
// max_speed must be positive.
double servo_speed(double gain, double measured, double target, double max_speed);

// The servo acts on any box (boundary/boundary.hpp), a pair being the two faces normal to an
// axis. Mean compressive stress of the contacts on the two walls of a pair (Pa), of the contacts
// and the pore water (the total stress), and their total contact count.
inline double pair_stress(const Boundary& box, int pair, double thickness) {
  return box.axis_stress(pair, thickness);
}
// The springs' part of pair_stress (without the contacts' dashpots).
inline double pair_spring_stress(const Boundary& box, int pair, double thickness) {
  return box.axis_spring_stress(pair, thickness);
}
inline double pair_total_stress(const Boundary& box, int pair, double thickness) {
  return box.axis_total_stress(pair, thickness);
}
inline int pair_contacts(const Boundary& box, int pair) { return box.axis_contacts(pair); }
// Length of the walls of a pair (height for the x pair, width for the y pair).
inline double pair_length(const Boundary& box, int pair) { return box.face_length(pair); }

// Sets the velocities of a pair so that each wall moves out of the sample at outward_speed.
inline void set_pair_outward_speed(Boundary& box, int pair, double outward_speed) {
  box.set_outward_speed(pair, outward_speed);
}

// One servo update of a pair: gain from the current contacts, speed towards the target.
// Returns the outward speed set.
struct ServoSettings {
  double alpha = kDefaultServoAlpha;
  double kn = 0.0;          // N/m
  bool dashpots = false;    // the contacts carry normal dashpots (viscous damping)
  double max_speed = 0.0;   // m/s
  double dt = 0.0;          // s
  double thickness = 1.0;   // m
  long integral_steps = 0;  // integral time in steps; 0: proportional only
  // The cylinder method: the water's stiffness against each pair (N/m) in the gain.
  std::array<double, 2> water_stiffness{};
};
// `integral` (Pa): the state of the integral action, advanced by the call; null or
// integral_steps 0: proportional only. `feed_forward` (m/s): an outward speed the pair needs
// whatever the error (the cylinder method: the speed that keeps the area, since the water is
// nearly incompressible next to the skeleton), added to the servo's correction before the cap.
double servo_pair(Boundary& box, int pair, double target, const ServoSettings& settings,
                  double* integral = nullptr, double feed_forward = 0.0);

}  // namespace polydem

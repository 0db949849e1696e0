#include "boundary/servo.hpp"

#include <algorithm>
#include <cmath>

#include "util/error.hpp"

namespace polydem {

double servo_gain(double alpha, double wall_length, double thickness, double kn, int contacts,
                  double dt, double water) {
  if (!(kn > 0.0) || !(wall_length > 0.0) || !(thickness > 0.0) || !(dt > 0.0))
    throw Error("servo: stiffness, wall length, thickness and time step must be positive");
  if (!(water >= 0.0)) throw Error("servo: the water's stiffness must be non-negative");
  const int nc = std::max(contacts, 1);
  return alpha * wall_length * thickness / (nc * (kn * dt) + water * dt);
}

double servo_speed(double gain, double measured, double target, double max_speed) {
  if (!(max_speed > 0.0)) throw Error("servo: the maximum wall speed must be positive");
  const double v = gain * (measured - target);
  if (!std::isfinite(v)) return measured > target ? max_speed : -max_speed;
  return std::clamp(v, -max_speed, max_speed);
}

double servo_pair(Boundary& walls, int pair, double target, const ServoSettings& s,
                  double* integral, double feed_forward) {
  const int per_wall = (pair_contacts(walls, pair) + 1) / 2;
  const double gain = servo_gain(s.alpha, pair_length(walls, pair), s.thickness, s.kn, per_wall,
                                 s.dt, s.water_stiffness[pair]);
  const double total = pair_stress(walls, pair, s.thickness);
  // With dashpots the proportional part acts on the springs' stress (the header says why); the
  // integral on the whole, so that the wall stress itself settles at the target.
  const double measured = s.dashpots ? pair_spring_stress(walls, pair, s.thickness) : total;
  const bool integrating = integral && s.integral_steps > 0;
  const double advanced =
      integrating ? *integral + (total - target) / static_cast<double>(s.integral_steps) : 0.0;
  const double wanted = feed_forward + gain * ((measured + advanced) - target);
  double v;
  if (!std::isfinite(wanted))
    v = measured > target ? s.max_speed : -s.max_speed;
  else
    v = std::clamp(wanted, -s.max_speed, s.max_speed);
  if (!(s.max_speed > 0.0)) throw Error("servo: the maximum wall speed must be positive");
  if (integrating && std::isfinite(advanced) && std::fabs(wanted) < s.max_speed)
    *integral = advanced;
  set_pair_outward_speed(walls, pair, v);
  return v;
}

}  // namespace polydem

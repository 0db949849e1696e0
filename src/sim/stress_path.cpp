// The laboratory's one control law (sim/stress_path.hpp).
#include "sim/stress_path.hpp"

namespace polydem {

double axis_target(const AxisControl& control, double other_stress) {
  switch (control.coupling) {
    case Coupling::ConstantMean:
      return 2.0 * control.parameter - other_stress;
    case Coupling::Ratio:
      return control.parameter * other_stress;
    case Coupling::Offset:
      return other_stress + control.parameter;
    case Coupling::None:
      break;
  }
  return control.target;
}

double constant_area_speed(const Boundary& box, double area, double dt) {
  const double next_height = box.extent_after(kPairY, dt);
  const double next_width = area / next_height;
  return 0.5 * (next_width - box.width()) / dt;
}

double drive_axis(Boundary& box, int axis, const AxisControl& control, const ServoSettings& servo,
                  double other_stress, double* integral, double feed_forward) {
  if (control.drive == AxisDrive::StrainRate) {
    const double speed = strain_rate_speed(control.rate, control.length);
    set_pair_outward_speed(box, axis, speed);
    return speed;
  }
  return servo_pair(box, axis, axis_target(control, other_stress), servo, integral, feed_forward);
}

}  // namespace polydem

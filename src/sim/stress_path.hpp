#pragma once
// One control law for every stress path of the laboratory (after geoLAMMPS's `fix multistress`
// and YADE's TriaxialStressController): each axis of the box is driven either by a stress
// target, through the wall servo (boundary/servo.hpp: its gain, cap, integral and dashpot
// handling), or by a strain rate on a reference length (a rate of 0 holds the faces still);
// and the lateral axis may follow the axial one by a coupled rule:
//   constant mean stress  s_lateral = 2 p0 - s_axial       (p = (s1 + s3)/2 held at p0)
//   stress ratio          s_lateral = K s_axial            (s3/s1 = K held)
//   deviator              s_axial = s_lateral + q(t)       (a cyclic test's q)
//   constant area         W' = A0 / H'                     (undrained by constant volume)
// Compression is positive for stresses and strain rates: a positive rate brings the two faces
// of the axis together (manual/physics.md, Conventions).
//
// The consolidation stage (isotropic, K0, a held ratio) and the shear stage (compression,
// extension, constant p', undrained) are this law with their own axis controls; the stage only
// says when the path is done (sim/laboratory.hpp).
#include "boundary/servo.hpp"

namespace polydem {

enum class AxisDrive {
  Stress,      // servo at a stress target (Pa)
  StrainRate,  // the faces move at a strain rate (1/s, compression positive) of a length
};

// How the target of a stress-driven axis follows the other axis's stress.
enum class Coupling {
  None,          // the target as given
  ConstantMean,  // target = 2 p0 - s_other (parameter p0, Pa)
  Ratio,         // target = K s_other (parameter K)
  Offset,        // target = s_other + q (parameter q, Pa: a deviator on top of the other axis)
};

struct AxisControl {
  AxisDrive drive = AxisDrive::Stress;
  double target = 0.0;  // Pa, for Stress without coupling
  Coupling coupling = Coupling::None;
  double parameter = 0.0;  // p0 (Pa) or K of the coupling
  double rate = 0.0;       // 1/s, for StrainRate (compression positive; 0: faces still)
  double length = 0.0;     // m, the reference length the rate is on (H0 of a shear)

  static AxisControl stress(double target) {
    AxisControl c;
    c.target = target;
    return c;
  }
  static AxisControl strain_rate(double rate, double length) {
    AxisControl c;
    c.drive = AxisDrive::StrainRate;
    c.rate = rate;
    c.length = length;
    return c;
  }
  static AxisControl held() { return strain_rate(0.0, 0.0); }
  static AxisControl coupled(Coupling coupling, double parameter) {
    AxisControl c;
    c.coupling = coupling;
    c.parameter = parameter;
    return c;
  }
};

// The stress target of a stress-driven axis given the other axis's stress (Pa).
double axis_target(const AxisControl& control, double other_stress);

// The outward speed of each face of an axis driven at `rate` on `length`: -rate * length / 2
// (both faces move, so the extent changes at rate * length).
inline double strain_rate_speed(double rate, double length) { return -(0.5 * rate * length); }

// The outward speed of the x faces that keeps the area at `area` once the y faces have moved
// for dt at their current velocities: (area / H' - W) / (2 dt).
double constant_area_speed(const Boundary& box, double area, double dt);

// Drives one axis for the next step by its control and returns the outward speed set: the
// servo (with `integral` and `feed_forward` as servo_pair takes them) or the strain rate.
// `other_stress` is what a coupled target follows.
double drive_axis(Boundary& box, int axis, const AxisControl& control, const ServoSettings& servo,
                  double other_stress = 0.0, double* integral = nullptr, double feed_forward = 0.0);

}  // namespace polydem

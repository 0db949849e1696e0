// The PFC stress servo law (boundary/servo.hpp): gain, sign, symmetric pair motion, hard cap.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "boundary/servo.hpp"
#include "boundary/walls.hpp"
#include "util/error.hpp"

using namespace polydem;

TEST(Servo, GainIsAlphaLengthThicknessOverStiffnessContactsStep) {
  // G = alpha L t / (kn Nc dt) = 0.5 * 0.1 * 1 / (2e8 * 10 * 1e-6)
  EXPECT_DOUBLE_EQ(servo_gain(0.5, 0.1, 1.0, 2e8, 10, 1e-6), 0.05 / 2000.0);
}

TEST(Servo, GainCountsAtLeastOneContact) {
  EXPECT_DOUBLE_EQ(servo_gain(0.5, 0.1, 1.0, 2e8, 0, 1e-6),
                   servo_gain(0.5, 0.1, 1.0, 2e8, 1, 1e-6));
}

TEST(Servo, GainRejectsNonPositiveInputs) {
  EXPECT_THROW(servo_gain(0.5, 0.1, 1.0, 0.0, 1, 1e-6), Error);
  EXPECT_THROW(servo_gain(0.5, 0.1, 1.0, 1e8, 1, 0.0), Error);
  EXPECT_THROW(servo_gain(0.5, 0.0, 1.0, 1e8, 1, 1e-6), Error);
}

TEST(Servo, WallMovesOutWhenStressAboveTargetAndInWhenBelow) {
  EXPECT_DOUBLE_EQ(servo_speed(1e-6, 210e3, 200e3, 1.0), 1e-6 * 10e3);
  EXPECT_DOUBLE_EQ(servo_speed(1e-6, 190e3, 200e3, 1.0), -1e-6 * 10e3);
  EXPECT_DOUBLE_EQ(servo_speed(1e-6, 200e3, 200e3, 1.0), 0.0);
}

TEST(Servo, SpeedNeverExceedsTheCapWhateverTheGain) {
  const double cap = 0.02;
  for (double gain : {1e-9, 1e-3, 1.0, 1e6, 1e300}) {
    for (double error : {-1e9, -1.0, 1.0, 1e9}) {
      const double v = servo_speed(gain, 200e3 + error, 200e3, cap);
      EXPECT_LE(std::fabs(v), cap) << "gain " << gain << " error " << error;
    }
  }
  EXPECT_DOUBLE_EQ(servo_speed(1.0, 1e9, 0.0, cap), cap);
  EXPECT_DOUBLE_EQ(servo_speed(1.0, -1e9, 0.0, cap), -cap);
  // An infinite gain (no contact stiffness information) still gives the cap, not inf or NaN.
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(servo_speed(inf, 1.0, 0.0, cap), cap);
  EXPECT_DOUBLE_EQ(servo_speed(inf, 0.0, 1.0, cap), -cap);
  EXPECT_THROW(servo_speed(1.0, 1.0, 0.0, 0.0), Error);
}

TEST(Servo, PairWallsMoveSymmetricallyOutward) {
  Walls w;
  w.active = true;
  w.position = {0.0, 1.0, 0.0, 2.0};
  set_pair_outward_speed(w, kPairX, 0.5);
  EXPECT_DOUBLE_EQ(w.velocity[kLeft], -0.5);
  EXPECT_DOUBLE_EQ(w.velocity[kRight], 0.5);
  set_pair_outward_speed(w, kPairY, -0.25);  // inward: bottom up, top down
  EXPECT_DOUBLE_EQ(w.velocity[kBottom], 0.25);
  EXPECT_DOUBLE_EQ(w.velocity[kTop], -0.25);
  w.move(1.0);
  EXPECT_DOUBLE_EQ(0.5 * (w.position[kLeft] + w.position[kRight]), 0.5);  // centred
  EXPECT_DOUBLE_EQ(0.5 * (w.position[kBottom] + w.position[kTop]), 1.0);
}

namespace {

// A box 0.1 wide and 0.2 high whose left and right walls are pushed outwards by the given forces
// (N) through the given numbers of contacts.
Walls pushed_pair(double left, double right, int left_contacts, int right_contacts) {
  Walls w;
  w.active = true;
  w.position = {0.0, 0.1, 0.0, 0.2};
  w.force[kLeft] = {-left, 0.0};
  w.force[kRight] = {right, 0.0};
  w.contacts[kLeft] = left_contacts;
  w.contacts[kRight] = right_contacts;
  return w;
}

}  // namespace

TEST(Servo, PairUpdateUsesMeanStressOfBothWalls) {
  // Left wall pushed by 30 kN, right by 10 kN: stresses 150 kPa and 50 kPa on L = 0.2, t = 1.
  Walls w = pushed_pair(30e3, 10e3, 3, 1);
  EXPECT_DOUBLE_EQ(pair_stress(w, kPairX, 1.0), 100e3);
  EXPECT_EQ(pair_contacts(w, kPairX), 4);
  ServoSettings s;
  s.alpha = 0.5;
  s.kn = 1e8;
  s.dt = 1e-6;
  s.max_speed = 1e3;
  const double v = servo_pair(w, kPairX, 80e3, s);
  // Nc per wall: 4 contacts on the pair, 2 per wall.
  EXPECT_DOUBLE_EQ(v, servo_gain(0.5, 0.2, 1.0, 1e8, 2, 1e-6) * 20e3);
  EXPECT_DOUBLE_EQ(w.velocity[kRight], v);
  EXPECT_DOUBLE_EQ(w.velocity[kLeft], -v);
}

// With dashpots the proportional part sees the springs' stress only (the dashpots' part of the
// wall force answers the wall's speed at once), with the springs' gain; the integral part sees
// the whole stress. Without dashpots the two are the same number.
TEST(Servo, WithDashpotsTheProportionalPartActsOnTheSpringsStress) {
  // Both walls pushed by 50 kN (250 kPa on L = 0.2, t = 1), 10 kN of it by the dashpots.
  Walls w = pushed_pair(50e3, 50e3, 2, 2);
  w.dashpot[kLeft] = w.dashpot[kRight] = 10e3;
  EXPECT_DOUBLE_EQ(pair_stress(w, kPairX, 1.0), 250e3);
  EXPECT_DOUBLE_EQ(pair_spring_stress(w, kPairX, 1.0), 200e3);
  ServoSettings s;
  s.kn = 1e8;
  s.dt = 1e-6;
  s.max_speed = 1e3;
  s.integral_steps = 10;
  const double gain = servo_gain(0.5, 0.2, 1.0, 1e8, 2, 1e-6);
  s.dashpots = true;
  double integral = 0.0;
  // Target 180 kPa: the springs' error is 20 kPa, the integral advances by 70 kPa / 10.
  EXPECT_DOUBLE_EQ(servo_pair(w, kPairX, 180e3, s, &integral), gain * ((200e3 + 7e3) - 180e3));
  EXPECT_DOUBLE_EQ(integral, 7e3);
  s.dashpots = false;
  integral = 0.0;
  EXPECT_DOUBLE_EQ(servo_pair(w, kPairX, 180e3, s, &integral), gain * ((250e3 + 7e3) - 180e3));
}

namespace {

// A pair of walls against a plant whose stress grows as the sample behind them expands at a
// steady rate: sigma = K (demand - opening), demand advancing by v_demand dt per step, opening
// the outward travel of each wall (the drained shear's lateral walls as the sample dilates).
// The plant is softer than the kn Nc the gain assumes (loop gain 0.1 per step, as behind real
// wall contacts). Returns |sigma - target| / target after `steps` steps.
double steady_error(long integral_steps, long steps) {
  Walls w;
  w.active = true;
  w.position = {0.0, 0.1, 0.0, 0.2};
  w.contacts[kLeft] = w.contacts[kRight] = 10;
  ServoSettings s;
  s.kn = 1e8;
  s.dt = 1e-6;
  s.max_speed = 10.0;
  s.integral_steps = integral_steps;
  const double target = 200e3, stiffness = 1e9, v_demand = 0.05;  // Pa/m, m/s
  double integral = 0.0, demand = target / stiffness, opening = 0.0, sigma = target;
  for (long n = 0; n < steps; ++n) {
    const double force = sigma * w.height() * 1.0;
    w.force[kLeft] = {-force, 0.0};
    w.force[kRight] = {force, 0.0};
    const double v = servo_pair(w, kPairX, target, s, &integral);
    opening += v * s.dt;
    demand += v_demand * s.dt;
    sigma = stiffness * (demand - opening);
  }
  return std::fabs(sigma - target) / target;
}

}  // namespace

// A proportional servo keeps a wall moving only through a standing error, v / G; the integral
// action removes it (the drained shear's lateral stress stays at sigma3 as the sample dilates).
TEST(Servo, IntegralActionRemovesTheStandingErrorOfASteadilyMovingWall) {
  const double proportional = steady_error(0, 20000);
  const double integral = steady_error(500, 20000);
  // v / G = 0.05 / (0.5 * 0.2 / (10 kn dt)) = 500 Pa.
  EXPECT_NEAR(proportional, 500.0 / 200e3, 1e-6);
  EXPECT_LT(integral, 1e-9);
}

// Anti-windup: while the speed is capped the integral does not grow, so a wall that had to run
// at its cap (an empty box) does not overshoot by the accumulated error afterwards.
TEST(Servo, IntegralDoesNotGrowWhileTheSpeedIsCapped) {
  Walls w;
  w.active = true;
  w.position = {0.0, 0.1, 0.0, 0.2};
  ServoSettings s;
  s.kn = 1e8;
  s.dt = 1e-6;
  s.max_speed = 1e-3;
  s.integral_steps = 100;
  double integral = 0.0;
  for (int n = 0; n < 50; ++n) servo_pair(w, kPairX, 200e3, s, &integral);  // no contacts
  EXPECT_DOUBLE_EQ(integral, 0.0);
  EXPECT_DOUBLE_EQ(w.velocity[kRight], -1e-3);  // inward at the cap
}

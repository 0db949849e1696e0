// The PFC stress servo law (boundary/servo.hpp): gain, sign, symmetric pair motion, hard cap.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "boundary/servo.hpp"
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

TEST(Servo, PairUpdateUsesMeanStressOfBothWalls) {
  Walls w;
  w.active = true;
  w.position = {0.0, 0.1, 0.0, 0.2};
  // Left wall pushed by 30 kN, right by 10 kN: stresses 150 kPa and 50 kPa on L = 0.2, t = 1.
  w.force[kLeft] = {-30e3, 0.0};
  w.force[kRight] = {10e3, 0.0};
  w.contacts[kLeft] = 3;
  w.contacts[kRight] = 1;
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

#include "fixture.hpp"

TEST_F(DeckTest, SetChangesVelocityOfOneOrAllParticles) {
  run("shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n"
      "material steel density 7800 kn 1.0e8 ks 5.0e7 friction 0.0\n"
      "create_particles single sq 0 0\n"
      "create_particles single sq 3e-3 0\n"
      "set particle 2 vx -1.0 omega 3\n");
  EXPECT_EQ(sim().particles().velocity[0].x, 0.0);
  EXPECT_EQ(sim().particles().velocity[1].x, -1.0);
  EXPECT_EQ(sim().particles().omega[1], 3.0);
  run("set particle all vy 2\n");
  EXPECT_EQ(sim().particles().velocity[0].y, 2.0);
  EXPECT_EQ(sim().particles().velocity[1].y, 2.0);
  expect_error("set particle 3 vx 1\n", "no particle with id 3");
  expect_error("set particle 1 speed 1\n", "unknown keyword 'speed'");
}

// Finite values beyond any grain are refused before any particle changes: `set vx 1e200` used
// to print ke inf (sim/value_checks.hpp).
TEST_F(DeckTest, SetRefusesSpeedsSpinsAndAnglesBeyondAnyGrain) {
  run("shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n"
      "material steel density 7800 kn 1.0e8 ks 5.0e7 friction 0.0\n"
      "create_particles single sq 0 0\n");
  expect_error("set particle all vx 1e200\n",
               R"(particle 1: the velocity must be finite and each component at most 3e\+08 m/s)");
  expect_error("set particle all omega -2e12\n",
               R"(particle 1: the spin must be finite and at most 1e\+12 rad/s)");
  expect_error("set particle all angle 1e300\n",
               R"(particle 1: the angle must be finite and at most 1e\+09 rad)");
  EXPECT_EQ(sim().particles().velocity[0].x, 0.0);
  run("set particle all vx 3e8 omega 1e12\n");  // the bounds themselves are allowed
  EXPECT_EQ(sim().particles().velocity[0].x, 3e8);
}

#include "fixture.hpp"

TEST_F(DeckTest, SetChangesVelocityOfOneOrAllParticles) {
  run("shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n"
      "material steel density 7800 kn 1.0e8 ks 5.0e7 friction 0.0\n"
      "create_particles single sq 0 0\n"
      "create_particles single sq 3e-3 0\n"
      "set particle 2 vx -1.0 omega 3\n");
  EXPECT_EQ(sim().particles.velocity[0].x, 0.0);
  EXPECT_EQ(sim().particles.velocity[1].x, -1.0);
  EXPECT_EQ(sim().particles.omega[1], 3.0);
  run("set particle all vy 2\n");
  EXPECT_EQ(sim().particles.velocity[0].y, 2.0);
  EXPECT_EQ(sim().particles.velocity[1].y, 2.0);
  expect_error("set particle 3 vx 1\n", "no particle with id 3");
  expect_error("set particle 1 speed 1\n", "unknown keyword 'speed'");
}

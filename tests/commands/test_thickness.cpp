#include "fixture.hpp"

TEST_F(DeckTest, ThicknessSetsTheSlabThicknessAndScalesMass) {
  run("thickness 2.0e-3\n"
      "shape sq vertices 0 0 1e-3 0 1e-3 1e-3 0 1e-3\n"
      "material m density 1000 kn 1e6 ks 1e6 friction 0.5\n"
      "create_particles single sq 0 0\n");
  EXPECT_DOUBLE_EQ(sim().thickness(), 2.0e-3);
  EXPECT_NEAR(sim().particles().mass[0], 1000 * 1e-6 * 2e-3, 1e-15);
}

TEST_F(DeckTest, ThicknessMustBePositiveAndComeBeforeParticles) {
  expect_error("thickness -1\n", "thickness must be positive");
  expect_error("thickness abc\n", "expected a number");
  expect_error(
      "shape sq vertices 0 0 1 0 1 1 0 1\n"
      "material m density 1 kn 1 ks 1 friction 0\n"
      "create_particles single sq 0 0\n"
      "thickness 2\n",
      R"(test\.in:4: thickness: thickness must be set before particles)");
}

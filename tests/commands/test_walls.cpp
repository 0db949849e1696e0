#include <cmath>

#include "analysis/thermo.hpp"
#include "fixture.hpp"

TEST_F(DeckTest, WallsBoxActivatesTheFourWalls) {
  run("walls box 0 0.07 0 0.14 kn 1e8 friction 0.0\n");
  const auto& w = sim().walls();
  EXPECT_TRUE(w.active);
  EXPECT_DOUBLE_EQ(w.position[polydem::kRight], 0.07);
  EXPECT_DOUBLE_EQ(w.position[polydem::kTop], 0.14);
  EXPECT_DOUBLE_EQ(w.kn, 1e8);
  EXPECT_DOUBLE_EQ(w.ks, -1.0);  // the material's value
  EXPECT_DOUBLE_EQ(w.friction, 0.0);
}

TEST_F(DeckTest, WallsRejectsBadInput) {
  expect_error("walls box 0 0.07 0\n", "walls: ");
  expect_error("walls cylinder 0 1 0 1\n", "expected 'box'");
  expect_error("walls box 1 0 0 1\n", "X0 < X1");
  expect_error("walls box 0 1 0 1 frction 0.1\n", "unknown keyword 'frction'");
}

TEST_F(DeckTest, WallsAfterParticlesOutsideTheBoxIsAnError) {
  expect_error(
      "shape sq vertices 0 0 1 0 1 1 0 1 scale 1e-3\n"
      "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
      "create_particles single sq 0.5 0.5\n"
      "walls box 0 0.1 0 0.1\n",
      "outside the box");
}

#include "fixture.hpp"

TEST_F(DeckTest, ShapeFromVerticesIsScaledAndCentred) {
  run("shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n");
  const int k = sim().find_shape("sq");
  ASSERT_GE(k, 0);
  EXPECT_NEAR(sim().shapes()[k].area, 4e-6, 1e-18);
  EXPECT_NEAR(sim().shapes()[k].vertices[0].x, -1e-3, 1e-15);
}

TEST_F(DeckTest, StudyShapesFileLoads) {
  run("include " POLYDEM_SOURCE_DIR "/examples/biaxial/shapes.in\n");
  EXPECT_EQ(sim().shapes().size(), 9u);
  // A10 by the shoelace formula: 6.7 mm^2; A06 is scaled by 0.6.
  EXPECT_NEAR(sim().shapes()[sim().find_shape("A10")].area, 6.7e-6, 1e-12);
  EXPECT_NEAR(sim().shapes()[sim().find_shape("A06")].area, 6.7e-6 * 0.36, 1e-12);
}

TEST_F(DeckTest, RegularShape) {
  run("shape hex regular 6 radius 1e-3\n");
  EXPECT_NEAR(sim().shapes()[0].area, 1.5 * std::sqrt(3.0) * 1e-6, 1e-15);
}

TEST_F(DeckTest, ShapeErrorsNameTheShape) {
  expect_error("shape bad vertices 0 0 1 0\n", "shape bad");
  expect_error("shape bad vertices 0 0 1 0 1\n", "x y pairs");
  expect_error("shape bad polygon 3\n", "expected 'vertices' or 'regular'");
  expect_error("shape bad vertices 0 0 1 0 1 1 scale 1 colour red\n", "unknown keyword 'colour'");
}

#include <cmath>
#include <utility>

#include "core/shape.hpp"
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
  expect_error("shape bad polygon 3\n", "expected 'vertices', 'regular' or 'random'");
  expect_error("shape bad vertices 0 0 1 0 1 1 scale 1 colour red\n", "unknown keyword 'colour'");
}

TEST_F(DeckTest, ElongatedAndRandomShapesCheckTheirValues) {
  run("shape long regular 6 radius 1e-3 aspect 2.5\n"
      "shape grain random 7 radius 1e-3 elongation 1.6 angularity 0.5 seed 11\n");
  EXPECT_NEAR(sim().shapes()[0].area, 2.5 * 1.5 * std::sqrt(3.0) * 1e-6, 1e-15);
  EXPECT_NEAR(polydem::shape_elongation(sim().shapes()[1]), 1.6, 1e-9);
  const std::pair<const char*, const char*> bad[] = {
      {"shape s regular 6 radius 1e-3 aspect 0.5\n", "aspect must be in \\[1, 10\\]"},
      {"shape s regular 6 radius 1e-3 aspect 11\n", "aspect must be in"},
      {"shape s regular 6 radius 1e-3 aspect nan\n", "expected a number for 'aspect'"},
      {"shape s regular 2 radius 1e-3\n", "N must be 3 to 16 vertices \\(got 2\\)"},
      {"shape s random 6 radius 1e-3\n", "random needs 'seed'"},
      {"shape s random 6 seed 3\n", "random needs 'radius'"},
      {"shape s random 6 radius 1e-3 seed 0\n", "seed must be a positive integer"},
      {"shape s random 6 radius 1e-3 seed 2.5\n", "expected an integer for 'seed'"},
      {"shape s random 17 radius 1e-3 seed 3\n", "N must be 3 to 16"},
      {"shape s random 6 radius -1 seed 3\n", "radius must be positive"},
      {"shape s random 6 radius 1e-3 elongation 0.9 seed 3\n", "elongation must be in \\[1, 10\\]"},
      {"shape s random 6 radius 1e-3 angularity 0.95 seed 3\n",
       "angularity must be in \\[0, 0.9\\]"},
      {"shape s random 3 radius 1e-3 angularity 0.5 seed 3\n",
       "angularity must be in \\[0, 0.45\\] for a triangle"},
      {"shape s random 6 radius 1e-3 angularity -0.1 seed 3\n", "angularity must be in"},
      {"shape s random 6 radius 1e-3 seed 3 spikes 2\n", "unknown keyword 'spikes'"},
  };
  for (const auto& [deck, regex] : bad)
    expect_error(deck, std::string("test\\.in:1: shape: (shape s: )?") + regex);
}

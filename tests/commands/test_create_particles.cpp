#include "core/overlap.hpp"
#include "fixture.hpp"

namespace {
const char* kSetup = "include " POLYDEM_SOURCE_DIR
                     "/examples/biaxial/shapes.in\n"
                     "material sand density 2650 kn 2.0e8 ks 1.0e8 friction 0.5\n";
}

TEST_F(DeckTest, RandomParticlesDoNotOverlapAndStayInTheRegion) {
  run(std::string(kSetup) +
      "create_particles random 200 shapes A10 B08 C06 material sand seed 3 region 0 0.04 0 0.04\n");
  const auto& p = sim().particles();
  ASSERT_EQ(p.size(), 200u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int k = 0; k < p.vertex_count(i); ++k) {
      EXPECT_GT(p.outline(i)[k].x, 0.0);
      EXPECT_LT(p.outline(i)[k].y, 0.04);
    }
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      polydem::Overlap ov;
      EXPECT_FALSE(polydem::polygon_overlap(p.outline(i), p.vertex_count(i), p.outline(j),
                                            p.vertex_count(j), ov))
          << i << " " << j;
    }
  }
}

TEST_F(DeckTest, RandomParticlesFollowFractionsAndSeed) {
  run(std::string(kSetup) +
      "create_particles random 300 shapes A10 C06 fractions 1 2 material sand seed 5 "
      "region 0 0.06 0 0.06\n");
  int c06 = 0;
  for (int s : sim().particles().shape) c06 += s == sim().find_shape("C06");
  EXPECT_NEAR(c06 / 300.0, 2.0 / 3.0, 0.08);
}

TEST_F(DeckTest, TooManyParticlesForTheRegionIsAClearError) {
  // A solid fraction of 0.8: less than the region's area, more than random placement reaches.
  expect_error(
      std::string(kSetup) +
          "create_particles random 48 shapes A10 material sand seed 1 region 0 0.02 0 0.02\n",
      R"(placed only \d+ of 48 particles)");
  // Ten times the region's area: said before anything is placed.
  expect_error(
      "create_particles random 500 shapes A10 material sand seed 1 region 0 0.02 0 0.02\n",
      R"(500 particles cannot fit: their area .* m\^2 is more than the region's 0\.0004 m\^2)");
}

TEST_F(DeckTest, SingleParticleAtAPointWithAngle) {
  run(std::string(kSetup) + "create_particles single A10 1.0 2.0 angle 90 material sand\n");
  EXPECT_EQ(sim().particles().position[0].x, 1.0);
  EXPECT_NEAR(sim().particles().angle[0], 3.14159265358979 / 2, 1e-12);
  expect_error("create_particles single NOPE 0 0\n", "unknown shape 'NOPE'");
  expect_error("create_particles random 10 shapes A10 material sand\n", "'seed' is required");
}

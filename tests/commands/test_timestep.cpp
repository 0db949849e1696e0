#include "fixture.hpp"

namespace {
const char* kSquare =
    "shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n"
    "material steel density 7800 kn 1.0e8 ks 5.0e7 friction 0.0\n"
    "create_particles single sq 0 0\n";
}

TEST_F(DeckTest, AutoTimestepIsSafetyTimesCriticalStep) {
  run(std::string(kSquare) + "timestep auto 0.1\n");
  // Square of side a: I / r^2 = (m a^2 / 6) / (a^2 / 2) = m / 3 governs.
  const double m = 7800 * 4e-6;
  EXPECT_NEAR(sim().timestep(), 0.1 * 2.0 * std::sqrt(m / 3.0 / 1e8), 1e-15);
}

TEST_F(DeckTest, LargeFixedTimestepWarns) {
  run(std::string(kSquare) + "timestep 1.0e-3\n");
  EXPECT_NE(output().find("WARNING"), std::string::npos);
  EXPECT_DOUBLE_EQ(sim().timestep(), 1.0e-3);
  expect_error("timestep 0\n", "time step must be positive");
  expect_error("timestep auto 2\n", "safety must be in");
}

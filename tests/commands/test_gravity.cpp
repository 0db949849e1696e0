#include "fixture.hpp"

TEST_F(DeckTest, GravitySetsTheAcceleration) {
  run("gravity 0 -9.81\n");
  EXPECT_DOUBLE_EQ(sim().gravity().y, -9.81);
  expect_error("gravity 1\n", R"(test\.in:1: gravity:)");
}

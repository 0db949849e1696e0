#include "fixture.hpp"

TEST_F(DeckTest, DrainOpensAndClosesAWallsReservoir) {
  run("drain xlo pressure 10e3\n"
      "drain yhi pressure -5e3\n");
  const auto& drains = sim().lab().drains;
  EXPECT_TRUE(drains[polydem::kLeft].open);
  EXPECT_DOUBLE_EQ(drains[polydem::kLeft].pressure, 10e3);
  EXPECT_TRUE(drains[polydem::kTop].open);
  EXPECT_DOUBLE_EQ(drains[polydem::kTop].pressure, -5e3);
  EXPECT_FALSE(drains[polydem::kRight].open);
  EXPECT_FALSE(drains[polydem::kBottom].open);
  run("drain xlo none\n");
  EXPECT_FALSE(sim().lab().drains[polydem::kLeft].open);
  EXPECT_TRUE(sim().lab().drains[polydem::kTop].open);
}

TEST_F(DeckTest, DrainChecksItsWallAndPressure) {
  expect_error("drain left pressure 1e3\n", "expected a wall xlo, xhi, ylo or yhi, got 'left'");
  expect_error("drain xlo pressure nan\n", "expected a number for .pressure.");
  expect_error("drain xlo pressure\n", "drain: ");
  expect_error("drain xlo pressure 1 2\n", "drain: ");
  expect_error("drain xlo none 3\n", "drain: ");
  expect_error("drain xlo open\n", "expected 'pressure P' or 'none', got 'open'");
  expect_error("drain\n", "drain: ");
  expect_error("drain xlo pressure 1e300\n",
               R"(drain: the reservoir pressure must be in \[-1e\+09, 1e\+09\] Pa, got 1e300)");
  expect_error("drain ylo pressure -2e9\n", "the reservoir pressure must be in");
}

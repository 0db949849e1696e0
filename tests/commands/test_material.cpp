#include "fixture.hpp"

TEST_F(DeckTest, MaterialStoresItsProperties) {
  run("material sand density 2650 kn 2.0e8 ks 1.0e8 friction 0.5\n");
  ASSERT_EQ(sim().materials().size(), 1u);
  EXPECT_EQ(sim().materials()[0].density, 2650);
  EXPECT_EQ(sim().materials()[0].kn, 2.0e8);
  EXPECT_EQ(sim().materials()[0].ks, 1.0e8);
  EXPECT_EQ(sim().materials()[0].friction, 0.5);
}

TEST_F(DeckTest, MaterialNeedsEveryPropertyWithSensibleValues) {
  expect_error("material sand density 2650 kn 2e8 ks 1e8\n", "'friction' is required");
  expect_error("material sand density -1 kn 2e8 ks 1e8 friction 0.5\n", "density must be positive");
  expect_error("material sand density 2650 kn 2e8 ks 1e8 friction 0.5 friction 0.3\n",
               "given twice");
}

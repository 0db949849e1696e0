#include "fixture.hpp"

TEST_F(DeckTest, UnitsSiIsAccepted) { EXPECT_NO_THROW(run("units si\n")); }

TEST_F(DeckTest, UnitsOtherThanSiAreAnError) {
  expect_error("units lj\n", R"(test\.in:1: units: unit style 'lj' is not supported)");
  expect_error("units\n", R"(test\.in:1: units:)");
}

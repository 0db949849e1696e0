#include <cmath>

#include "analysis/thermo.hpp"
#include "fixture.hpp"

TEST_F(DeckTest, UndrainedCylinderIsNotAvailableYet) {
  expect_error("undrained cylinder diameter 450e-6\n", "undrained: .*not available yet");
  expect_error("undrained sealed\n", "expected 'constant_volume' or 'cylinder', got 'sealed'");
  expect_error("undrained\n", "undrained: ");
}

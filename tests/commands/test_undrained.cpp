#include <cmath>

#include "analysis/thermo.hpp"
#include "fixture.hpp"

TEST_F(DeckTest, UndrainedCylinderTakesItsSettingsAndChecksThem) {
  run("undrained cylinder kw 2.2e8 viscosity 1.0e-3 diameter 450e-6 u0 10e3 remesh 150\n");
  EXPECT_EQ(sim().lab.drainage, polydem::Drainage::Cylinder);
  EXPECT_DOUBLE_EQ(sim().lab.cylinder.kw, 2.2e8);
  EXPECT_DOUBLE_EQ(sim().lab.cylinder.viscosity, 1.0e-3);
  EXPECT_DOUBLE_EQ(sim().lab.cylinder.diameter, 450e-6);
  EXPECT_DOUBLE_EQ(sim().lab.cylinder.u0, 10e3);
  EXPECT_EQ(sim().lab.cylinder.remesh_every, 150);
  expect_error("undrained cylinder viscosity 1e-3 diameter 450e-6 u0 10e3\n", "'kw' is required");
  expect_error("undrained cylinder kw 0 viscosity 1e-3 diameter 450e-6 u0 10e3\n",
               "kw \\(the bulk modulus of the water, Pa\\) must be in \\[1000, 1e\\+13\\], got 0");
  expect_error("undrained cylinder kw 1e-300 viscosity 1e-3 diameter 450e-6 u0 10e3\n",
               "kw .* must be in");
  expect_error("undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 1e300 u0 10e3\n",
               "diameter .* must be in");
  expect_error("undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 450e-6 u0 1e300\n",
               "u0 .* must be in");
  expect_error("undrained cylinder kw 2.2e9 viscosity -1 diameter 450e-6 u0 10e3\n",
               "viscosity .* must be in");
  expect_error("undrained cylinder kw 2.2e9 viscosity 1e-3 diameter inf u0 10e3\n",
               "expected a number for 'diameter', got 'inf'");
  expect_error("undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 4e-4 u0 nan\n",
               "expected a number for 'u0', got 'nan'");
  expect_error("undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 4e-4 u0 0 remesh 0\n",
               "remesh must be at least 1");
  expect_error("undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 4e-4 u0 0 colour red\n",
               "colour");
  expect_error("undrained sealed\n", "expected 'constant_volume' or 'cylinder', got 'sealed'");
  expect_error("undrained\n", "undrained: ");
}

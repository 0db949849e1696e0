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

// The cylinder method holds the total lateral stress of the start: a sample whose grains do
// not press on the lateral walls is refused, and leaves no pore network behind.
TEST_F(DeckTest, CylinderShearNeedsASampleThatPressesOnItsLateralWalls) {
  expect_error(
      "units si\n"
      "shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3\n"
      "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
      "walls box 0 0.008 0 0.008\n"
      "create_particles random 6 shapes sq material m seed 3\n"
      "timestep auto 0.1\n"
      "undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 450e-6 u0 10e3\n"
      "shear axial rate 1 strain 0.01\n",
      R"(test\.in:8: shear: an undrained cylinder shear needs a sample that presses on its )"
      R"(lateral walls \(their contact stress is 0 Pa\): consolidate it first)");
  EXPECT_EQ(sim().pores, nullptr);
  EXPECT_FALSE(sim().lab.shearing);
}

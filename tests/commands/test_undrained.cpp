#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "analysis/thermo.hpp"
#include "fixture.hpp"
#include "sim/pore_pressure.hpp"

TEST_F(DeckTest, UndrainedCylinderTakesItsSettingsAndChecksThem) {
  run("undrained cylinder kw 2.2e8 viscosity 1.0e-3 diameter 450e-6 u0 10e3 remesh 150\n");
  EXPECT_EQ(sim().lab().drainage, polydem::Drainage::Cylinder);
  EXPECT_DOUBLE_EQ(sim().lab().cylinder.kw, 2.2e8);
  EXPECT_DOUBLE_EQ(sim().lab().cylinder.viscosity, 1.0e-3);
  EXPECT_DOUBLE_EQ(sim().lab().cylinder.diameter, 450e-6);
  EXPECT_DOUBLE_EQ(sim().lab().cylinder.u0, 10e3);
  EXPECT_EQ(sim().lab().cylinder.remesh_every, 150);
  expect_error("undrained cylinder viscosity 1e-3 diameter 450e-6 u0 10e3\n", "'kw' is required");
  expect_error(
      "undrained cylinder kw 0 viscosity 1e-3 diameter 450e-6 u0 10e3\n",
      "kw \\(the bulk modulus of the water, Pa\\) must be in \\[1000, 2.2e\\+11\\], got 0");
  expect_error("undrained cylinder kw 1e-300 viscosity 1e-3 diameter 450e-6 u0 10e3\n",
               "kw .* must be in");
  // Stiffer than 100 times real water: refused (kMaxWaterBulkModulus says why).
  expect_error("undrained cylinder kw 2.3e11 viscosity 1e-3 diameter 450e-6 u0 10e3\n",
               "kw .* must be in \\[1000, 2.2e\\+11\\], got 2.3e11");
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
  EXPECT_EQ(sim().find_force<polydem::PorePressure>(), nullptr);
  EXPECT_FALSE(sim().lab().shearing);
}

// Water stiffer than real water on a small sample: the shear runs without a warning (until the
// wall-cut grains' wetted outlines were closed on 2026-12-25 the mean pore pressure moved with
// the time step on tens of grains, and the shear warned; Cylinder.StiffWaterOnASmallSample...
// checks that it no longer does).
TEST_F(DeckTest, CylinderShearOfStiffWaterOnASmallSampleRunsWithoutWarning) {
  const std::string restart = write_file("sample.h5", "");
  run("shape sq vertices -0.0005 -0.0005 0.0005 -0.0005 0.0005 0.0005 -0.0005 0.0005\n"
      "material sand density 2650 kn 2e8 ks 1e8 friction 0.5\n"
      "walls box 0 0.01 0 0.01\n"
      "create_particles random 12 shapes sq material sand seed 3\n"
      "contact linear damping local 0.7\n"
      "consolidate 100e3\n"
      "write_restart " +
      restart + "\n");
  const std::string shear =
      " viscosity 1e-3 diameter 450e-6 u0 10e3\n"
      "shear axial rate 10 strain 0.0001\n";
  for (const char* kw : {"2.2e9", "2.2e10", "2.2e11"}) {
    clear_output();
    run("clear\nread_restart " + restart + "\nundrained cylinder kw " + kw + shear);
    EXPECT_EQ(output().find("WARNING"), std::string::npos) << kw << ": " << output();
  }
}

// The drainage number (manual/commands/undrained.md): the cylinder shear's log gives the time
// the pores' pressures take to even out, the number and the flow pressure, and the keywords on
// every thermo row of the shear are drainage = teq R / 1% and uflow = Kw R teq (the same for Kw
// 2.2e9 and 2.2e10: it is the pipes' and the rate's), uspread between 0 and half the pores'
// range; all 0 without a network.
TEST_F(DeckTest, CylinderShearReportsItsDrainageNumberAndFlowPressure) {
  const std::string restart = write_file("sample.h5", "");
  run("shape sq vertices -0.0005 -0.0005 0.0005 -0.0005 0.0005 0.0005 -0.0005 0.0005\n"
      "material sand density 2650 kn 2e8 ks 1e8 friction 0.5\n"
      "walls box 0 0.01 0 0.01\n"
      "create_particles random 30 shapes sq material sand seed 3\n"
      "contact linear damping local 0.7\n"
      "consolidate 100e3\n"
      "write_restart " +
      restart + "\n");
  double value = 0.0;
  for (const char* name : {"teq", "drainage", "uflow", "uspread"}) {
    ASSERT_TRUE(polydem::thermo_value(sim(), name, value));
    EXPECT_EQ(value, 0.0) << name;
  }
  std::array<double, 2> first_uflow{};
  for (int k = 0; k < 2; ++k) {
    const double kw = k == 0 ? 2.2e9 : 2.2e10;
    clear_output();
    run("clear\nread_restart " + restart + "\nundrained cylinder kw " + std::to_string(kw) +
        " viscosity 1e-3 diameter 450e-6 u0 10e3\n"
        "thermo 40\nthermo_style custom step erate teq drainage uflow uspread umin umax\n"
        "thermo_modify format float %.15g\nshear axial rate 2 strain 0.0005\n");
    const std::string out = output();
    EXPECT_NE(out.find("pore network: its pressures even out in "), std::string::npos) << out;
    EXPECT_NE(out.find("drainage number"), std::string::npos);
    std::istringstream lines(out);
    std::string line;
    int rows = 0;
    while (std::getline(lines, line)) {
      std::istringstream words(line);
      long step = 0;
      double erate, teq, drainage, uflow, spread, umin, umax;
      if (!(words >> step >> erate >> teq >> drainage >> uflow >> spread >> umin >> umax)) continue;
      if (erate <= 0.0) continue;
      ++rows;
      EXPECT_GT(teq, 0.0) << line;
      EXPECT_NEAR(drainage, teq * erate / 0.01, 1e-12 * drainage) << line;
      EXPECT_NEAR(uflow, kw * erate * teq, 1e-12 * uflow) << line;
      EXPECT_GE(spread, 0.0) << line;
      EXPECT_LE(spread, 0.5 * (umax - umin) * (1.0 + 1e-12) + 1e-9) << line;
      if (rows == 1) first_uflow[static_cast<std::size_t>(k)] = uflow;
    }
    EXPECT_GT(rows, 2) << out;
  }
  EXPECT_NEAR(first_uflow[1], first_uflow[0], 1e-6 * first_uflow[0]);
}

// The slab's thickness t scales every mass, contact stiffness (kn, ks given per slab), pore
// volume and pipe conductance alike, so a cylinder shear of the same sample at t = 1 m and at
// t = 0.25 m (a power of two: every scaled number is exact in binary, so the samples are the
// same grain for grain) gives the same u, q and spread of the pores' pressures, to 1e-6 of the
// consolidation pressure. Before the pipes scaled with t the thin slab's pores drained four times
// faster: u 63.4 against 60.1 kPa, spread 0.79 against 3.11 kPa. (A factor like 0.1, inexact in
// binary, makes a different packing of 40 grains during the consolidation: e 0.324 against 0.309,
// drained too, so it tests the chaos of a small packing, not the scaling.)
TEST_F(DeckTest, CylinderShearDoesNotDependOnTheSlabThickness) {
  std::array<std::array<double, 3>, 2> result{};
  for (int k = 0; k < 2; ++k) {
    const double t = k == 0 ? 1.0 : 0.25;
    clear_output();
    run("clear\nthickness " + std::to_string(t) +
        "\nshape sq vertices -0.0005 -0.0005 0.0005 -0.0005 0.0005 0.0005 -0.0005 0.0005\n"
        "material sand density 2650 kn " +
        std::to_string(2e8 * t) + " ks " + std::to_string(1e8 * t) +
        " friction 0.5\n"
        "walls box 0 0.01 0 0.01\n"
        "create_particles random 40 shapes sq material sand seed 3\n"
        "contact linear damping local 0.7\n"
        "consolidate 100e3\n"
        "contact linear damping viscous 0.3\n"
        "undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 450e-6 u0 10e3\n"
        "shear axial rate 2 strain 0.003\n");
    for (int j = 0; j < 3; ++j)
      ASSERT_TRUE(polydem::thermo_value(sim(),
                                        j == 0   ? "u"
                                        : j == 1 ? "q"
                                                 : "uspread",
                                        result[static_cast<std::size_t>(k)][j]));
  }
  EXPECT_GT(std::fabs(result[0][0]), 1e3) << "the shear builds a pore pressure";
  EXPECT_GT(result[0][2], 10.0) << "and the pores are not even";
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(result[1][j], result[0][j], 0.1) << (j == 0 ? "u" : j == 1 ? "q" : "uspread");
}

// The run-time motion guards (sim/motion_guard.hpp): a wall's travel per step is bounded (the
// error names the rate or vmax and the time step), the walls never cross, and the blow-up
// checks also run on the state the final step of a run leaves.
#include <cmath>

#include "fixture.hpp"
#include "sim/laboratory.hpp"

namespace {

const char* const kSample =
    "shape sq vertices -0.0005 -0.0005 0.0005 -0.0005 0.0005 0.0005 -0.0005 0.0005\n"
    "material sand density 2650 kn 2e8 ks 1e8 friction 0.5\n"
    "walls box 0 0.01 0 0.01\n"
    "create_particles random 20 shapes sq material sand seed 1\n"
    "thermo 0\n";

}  // namespace

TEST_F(DeckTest, ShearTooFastForTheTimeStepIsRefusedNamingTheRateAndTheStep) {
  // Before: one step, a negative height, "sheared (drained) to axial strain 416", no error.
  run(kSample);
  expect_error("shear axial rate 1e9 strain 0.5 sigma3 1e5\n",
               R"(shear: the rate 1e\+09 /s moves a wall .* m per time step \(5e\+06 m/s with )"
               R"(the time step .* s\), more than 0\.05 of the mean particle size .* m: lower )"
               R"(the rate or the time step)");
  EXPECT_EQ(sim().step(), 0) << "refused before the first step";
  EXPECT_GT(sim().walls().height(), 0.0);
}

TEST_F(DeckTest, ServoCapTooFastForTheTimeStepIsRefused) {
  run(kSample);
  expect_error("shear axial rate 1 strain 0.01 sigma3 1e5 vmax 1e6\n",
               R"(shear: vmax 1e\+06 m/s moves a wall .* m per time step)");
  expect_error("consolidate 1e5 vmax 1e6\n", R"(consolidate: vmax 1e\+06 m/s moves a wall)");
  EXPECT_EQ(sim().step(), 0);
}

TEST_F(DeckTest, ShearAtAnOrdinaryRatePassesTheGuard) {
  run(std::string(kSample) + "shear axial rate 5 strain 0.001 sigma3 1e5\n");
  EXPECT_GT(sim().step(), 0);
  EXPECT_NEAR((sim().lab().height0 - sim().walls().height()) / sim().lab().height0, 0.001, 1e-4);
}

TEST_F(DeckTest, WallsThatCrossStopTheRunNamingTheStep) {
  // Walls set moving by hand (the API lets a program do what no deck command does), in an empty
  // box so that no particle stops the run first: the top wall passes the bottom one.
  run("walls box 0 0.01 0 0.01\ntimestep 1e-6\n");
  sim().modify_walls(
      [&](polydem::Walls& w) { w.velocity[polydem::kTop] = -3000.0; });  // 3 mm per step
  expect_error("run 100\n", R"(run: step 4: the walls no longer make a box \(width 0\.01 m, )"
                            R"(height -0\.002 m\): a wall moved too far in one step)");
}

TEST_F(DeckTest, BlowUpChecksRunOnTheStateTheFinalStepLeaves) {
  // Two squares side by side, closing at 0.45 of their bounding radius per step each: after one
  // step they overlap by 0.9 of it, which only the force evaluation after the step can see.
  const std::string deck =
      "shape sq vertices -0.0005 -0.0005 0.0005 -0.0005 0.0005 0.0005 -0.0005 0.0005\n"
      "material sand density 2650 kn 2e8 ks 1e8 friction 0.5\n"
      "create_particles single sq 0.003 0.005\n"
      "create_particles single sq 0.004 0.005\n"
      "timestep 1e-5\n"
      "set particle 1 vx 31.8\n"
      "set particle 2 vx -31.8\n"
      "thermo 0\n";
  run(deck);
  expect_error("run 1\n", R"(run: step 1: overlap too deep \(depth 0\.8.* of the particle )"
                          R"(radius\) between particles 1 and 2)");
}

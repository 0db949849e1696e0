#include <cmath>

#include "analysis/thermo.hpp"
#include "fixture.hpp"

namespace {
const char* kSample =
    "clear\n"
    "units si\n"
    "shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3\n"
    "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
    "contact linear damping local 0.7\n"
    "walls box 0 0.008 0 0.008\n"
    "create_particles random 6 shapes sq material m seed 3\n"
    "timestep auto 0.1\n"
    "thermo 0\n";
}

TEST_F(DeckTest, ConsolidateReachesPressureAndRestoresFriction) {
  run(std::string(kSample) + "consolidate 100e3 friction 0.0\n");
  EXPECT_DOUBLE_EQ(sim().lab().consolidation_pressure, 100e3);
  EXPECT_EQ(sim().contact().friction_override, -1.0);
  double wxx = 0.0;
  ASSERT_TRUE(polydem::thermo_value(sim(), "wxx", wxx));
  EXPECT_NEAR(wxx / 100e3, 1.0, 0.01);
  EXPECT_NE(output().find("consolidated"), std::string::npos);
}

TEST_F(DeckTest, ConsolidateNotConvergedSaysWhatWasReached) {
  // The default hold (5000 steps) cannot end within 50 steps: the message says so too.
  expect_error(std::string(kSample) + "consolidate 100e3 max_steps 50\n",
               R"(test\.in:10: consolidate: not converged in 50 steps: wall stresses x .* Pa.*)"
               R"(max_steps is not longer than the hold \(5000 steps\))");
  EXPECT_EQ(sim().contact().friction_override, -1.0);
  EXPECT_LT(sim().lab().consolidation_pressure, 0.0);
}

// A hold that cannot end within max_steps is refused before anything runs, not after
// max_steps of consolidation.
TEST_F(DeckTest, ConsolidateRefusesAHoldThatCannotEndWithinMaxSteps) {
  expect_error(std::string(kSample) + "consolidate 100e3 hold 500 max_steps 500\n",
               R"(test\.in:10: consolidate: hold 500 cannot end within max_steps 500)");
  EXPECT_EQ(sim().step(), 0);
}

TEST_F(DeckTest, ConsolidateRejectsBadInput) {
  expect_error("consolidate 100e3\n", "no walls");
  expect_error(std::string(kSample) + "consolidate 100e3 tole 0.1\n", "unknown keyword 'tole'");
  expect_error(std::string(kSample) + "consolidate -5\n", "must be positive");
}

// A stiffness number kn / (P t) below 100 warns before the consolidation runs: the overlaps
// would then be more than about 1% of the grains (at 10 the void ratio can come out negative).
TEST_F(DeckTest, ConsolidateWarnsOfASoftContactStiffnessForThePressure) {
  const auto consolidate_briefly = [&](const std::string& pressure) {
    try {
      run(std::string(kSample) + "consolidate " + pressure + " max_steps 1\n");
    } catch (const polydem::Error&) {  // not converged in one step: only the warning counts
    }
  };
  consolidate_briefly("100e3");  // kappa 1000: no warning
  EXPECT_EQ(output().find("stiffness number"), std::string::npos) << output();
  clear_output();
  consolidate_briefly("2e6");  // kappa 50
  EXPECT_NE(output().find("WARNING: test.in:10: consolidate: the stiffness number kn / (P t) = 50 "
                          "at P = 2e+06 Pa is below 100"),
            std::string::npos)
      << output();
}

#include <limits>

#include "fixture.hpp"

TEST_F(DeckTest, RunAdvancesTheClockAndPrintsTheSummary) {
  run("shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n"
      "material steel density 7800 kn 1.0e8 ks 5.0e7 friction 0.0\n"
      "create_particles single sq 0 0\n"
      "set particle 1 vx 1.0\n"
      "run 100\n");
  EXPECT_EQ(sim().step(), 100);
  EXPECT_GT(sim().particles().position[0].x, 0.0);
  EXPECT_NE(output().find("Loop time of"), std::string::npos);
  EXPECT_NE(output().find("for 100 steps with 1 particles"), std::string::npos);
  EXPECT_NE(output().find("Performance:"), std::string::npos);
  for (const char* section : {"Section |", "Neigh   |", "Pair    |", "Update  |", "Pore    |",
                              "Stage   |", "Output  |", "Other   |"})
    EXPECT_NE(output().find(section), std::string::npos) << section;
}

TEST_F(DeckTest, RunSectionTimesAreNonNegativeAndAddUpToTheLoopTime) {
  run("shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n"
      "material steel density 7800 kn 1.0e8 ks 5.0e7 friction 0.0\n"
      "create_particles single sq 0 0\n"
      "create_particles single sq 0.0019 0\n"
      "thermo 50\n");
  const polydem::RunSummary summary = sim().run(2000);
  double total = 0.0;
  for (double t : summary.section_seconds) {
    EXPECT_GE(t, 0.0);
    total += t;
  }
  // The sections cover the loop; the loop time also has the writers' end of run and the table.
  EXPECT_LE(total, summary.wall_seconds);
  EXPECT_GT(total, 0.5 * summary.wall_seconds);
  EXPECT_GT(summary.section_seconds[static_cast<int>(polydem::Section::Pair)], 0.0);
}

TEST_F(DeckTest, RunRejectsBadStepCounts) {
  expect_error("run -5\n", "non-negative");
  expect_error("run many\n", R"(test\.in:1: run:)");
}

// A step counter near its limit (a crafted restart) cannot wrap round to negative steps.
TEST_F(DeckTest, RunRefusesToPassTheLargestStepCount) {
  run("shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n"
      "material steel density 7800 kn 1.0e8 ks 5.0e7 friction 0.5\n"
      "create_particles single sq 0 0\n");
  sim().restore_clock(std::numeric_limits<long>::max() - 5, sim().time());
  expect_error("run 10\n", "run: the step counter \\(9223372036854775802\\) cannot advance by 10");
  EXPECT_EQ(sim().step(), std::numeric_limits<long>::max() - 5);
}

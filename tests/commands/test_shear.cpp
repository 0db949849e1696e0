#include <cmath>

#include "analysis/thermo.hpp"
#include "fixture.hpp"

namespace {
const char* kSample =
    "units si\n"
    "shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3\n"
    "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
    "contact linear damping local 0.7\n"
    "walls box 0 0.008 0 0.008\n"
    "create_particles random 6 shapes sq material m seed 3\n"
    "timestep auto 0.1\n"
    "thermo 0\n";
}

TEST_F(DeckTest, ShearRejectsMisspelledKeyword) {
  expect_error("shear axial rate 1.0 strian 0.40\n",
               R"(test\.in:1: shear: unknown keyword 'strian')");
}

TEST_F(DeckTest, ShearNeedsSigma3OrConsolidationWhenDrained) {
  expect_error(std::string(kSample) + "shear axial rate 1.0 strain 0.01\n", "needs sigma3");
  expect_error("shear axial rate 1.0\n", "'strain' is required");
  expect_error("shear lateral rate 1 strain 0.1\n", "expected 'axial'");
}

TEST_F(DeckTest, ShearRefusesWordsThatAConstantVolumeShearWouldIgnore) {
  expect_error(std::string(kSample) +
                   "undrained constant_volume\nshear axial rate 1.0 strain 0.01 sigma3 100e3\n",
               R"(test\.in:10: shear: 'sigma3' has no meaning in an undrained constant_volume )");
  expect_error("shear axial rate 1.0 strain 0.01 vmax 1.0\n",
               "'vmax' has no meaning in an undrained constant_volume shear");
}

TEST_F(DeckTest, ShearDrainedAfterConsolidationReachesTheStrain) {
  run(std::string(kSample) +
      "consolidate 100e3\n"
      "shear axial rate 5.0 strain 0.01\n"
      "variable ea equal ea\n"
      "print \"ea=${ea}\"\n");
  double ea = 0.0;
  ASSERT_TRUE(polydem::thermo_value(sim(), "ea", ea));
  EXPECT_GE(ea, 0.01);
  EXPECT_LT(ea, 0.0101);
  EXPECT_FALSE(sim().lab.shearing);
  EXPECT_NE(output().find("ea="), std::string::npos);
}

TEST_F(DeckTest, ShearConstantVolumeKeepsArea) {
  run(std::string(kSample) +
      "consolidate 100e3\n"
      "undrained constant_volume\n"
      "shear axial rate 5.0 strain 0.01\n");
  double ev = 1.0;
  ASSERT_TRUE(polydem::thermo_value(sim(), "ev", ev));
  EXPECT_LT(std::fabs(ev), 1e-9);
}

namespace {
std::vector<double> kinematics(const polydem::Simulation& s) {
  std::vector<double> out;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    out.push_back(s.particles.position[i].x);
    out.push_back(s.particles.position[i].y);
    out.push_back(s.particles.angle[i]);
    out.push_back(s.particles.velocity[i].x);
    out.push_back(s.particles.omega[i]);
  }
  for (double w : s.walls.position) out.push_back(w);
  if (s.pores)
    for (double u : s.pores->network().pressure()) out.push_back(u);
  return out;
}
}  // namespace

TEST_F(DeckTest, ShearResumedFromACheckpointEndsBitIdenticalToTheUninterruptedShear) {
  for (const char* mode :
       {"drained", "undrained constant_volume",
        "undrained cylinder kw 2.2e8 viscosity 1e-3 diameter 450e-6 u0 10e3 remesh 50"}) {
    const std::string checkpoint = write_file("placeholder", "") + ".h5";
    run("clear\n" + std::string(kSample) + "consolidate 100e3\n" + mode + "\n" + "restart 300 " +
        checkpoint +
        "\n"
        "shear axial rate 5.0 strain 0.01\n");
    const std::vector<double> uninterrupted = kinematics(sim());
    const long end_step = sim().step;
    // A new engine state from the last checkpoint (written during the shear), then resume.
    run("clear\nread_restart " + checkpoint + "\n");
    ASSERT_TRUE(sim().lab.shearing) << mode;
    ASSERT_LT(sim().step, end_step) << mode;
    run("shear resume\n");
    EXPECT_EQ(sim().step, end_step) << mode;
    EXPECT_EQ(kinematics(sim()), uninterrupted) << mode;
    EXPECT_EQ(sim().pores != nullptr, std::string(mode).find("cylinder") != std::string::npos);
  }
  expect_error("clear\n" + std::string(kSample) + "shear resume\n", "no shear to resume");
}

// `shear resume strain S` continues a shear to a larger strain: one that has ended (its walls
// stopped at its last step get the velocities that step would have given them), in the same
// deck or from a restart written after it, and one from a checkpoint written during it. Each
// must end on the state of one shear run straight to S, bit for bit.
TEST_F(DeckTest, ShearResumedToALargerStrainEndsBitIdenticalToOneShearToThatStrain) {
  for (const char* mode :
       {"drained", "undrained constant_volume",
        "undrained cylinder kw 2.2e8 viscosity 1e-3 diameter 450e-6 u0 10e3 remesh 50"}) {
    const std::string start =
        "clear\n" + std::string(kSample) + "consolidate 100e3\n" + mode + "\n";
    run(start + "shear axial rate 5.0 strain 0.01\n");
    const std::vector<double> straight = kinematics(sim());
    const long end_step = sim().step;
    // Ended in the same deck, then continued.
    run(start + "shear axial rate 5.0 strain 0.005\nshear resume strain 0.01\n");
    EXPECT_EQ(sim().step, end_step) << mode;
    EXPECT_EQ(kinematics(sim()), straight) << mode;
    EXPECT_FALSE(sim().lab.shearing) << mode;
    // Ended, written, read back, continued.
    const std::string ended = write_file("placeholder", "") + ".h5";
    run(start + "shear axial rate 5.0 strain 0.005\nwrite_restart " + ended + "\n");
    run("clear\nread_restart " + ended + "\nshear resume strain 0.01\n");
    EXPECT_EQ(sim().step, end_step) << mode;
    EXPECT_EQ(kinematics(sim()), straight) << mode;
    // From a checkpoint of a shorter shear, past its target.
    const std::string checkpoint = write_file("placeholder", "") + ".h5";
    run(start + "restart 300 " + checkpoint + "\nshear axial rate 5.0 strain 0.007\n");
    run("clear\nread_restart " + checkpoint + "\n");
    ASSERT_TRUE(sim().lab.shearing) << mode;
    run("shear resume strain 0.01\n");
    EXPECT_EQ(sim().step, end_step) << mode;
    EXPECT_EQ(kinematics(sim()), straight) << mode;
  }
  const std::string start = "clear\n" + std::string(kSample) + "consolidate 100e3\n";
  expect_error(start + "shear axial rate 5.0 strain 0.005\nshear resume\n",
               "the shear ended at its target strain: give `shear resume strain S`");
  expect_error(start + "shear axial rate 5.0 strain 0.005\nshear resume strain 0.004\n",
               "the shear is already at axial strain");
  expect_error(start +
                   "shear axial rate 5.0 strain 0.005\nconsolidate 100e3\n"
                   "shear resume strain 0.01\n",
               "the walls have moved since the shear ended");
  expect_error(start + "shear resume strain 0.01\n", "no shear to resume");
  expect_error(start + "shear axial rate 5.0 strain 0.005\nshear resume strain 1.5\n",
               "strain must be below 1");
  expect_error(start + "shear axial rate 5.0 strain 0.005\nshear resume strain -1\n",
               "S must be positive");
  expect_error(start + "shear axial rate 5.0 strain 0.005\nshear resume rate 2\n",
               "unknown keyword 'rate'");
}

TEST_F(DeckTest, ARefusedCylinderShearLeavesNoPoreNetwork) {
  run(std::string(kSample) + "consolidate 100e3\n" +
      "undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 450e-6 u0 10e3\n");
  expect_error("shear axial rate 1e9 strain 0.5\n", "shear: ");
  EXPECT_EQ(sim().pores, nullptr);
}

TEST_F(DeckTest, ParticlesAddedAfterACylinderShearNeedANewPoreNetwork) {
  run(std::string(kSample) + "consolidate 100e3\n" +
      "undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 450e-6 u0 10e3\n" +
      "shear axial rate 5.0 strain 0.002\n");
  ASSERT_NE(sim().pores, nullptr);
  // The network persists after the shear; a grain it does not know must not run without water.
  expect_error("create_particles single sq 0.004 0.004\nrun 10\n",
               "the pore network was made for 6 particles, not 7");
}

#include <cmath>

#include "analysis/thermo.hpp"
#include "fixture.hpp"
#include "sim/pore_pressure.hpp"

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
  EXPECT_FALSE(sim().lab().shearing);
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
  for (std::size_t i = 0; i < s.particles().size(); ++i) {
    out.push_back(s.particles().position[i].x);
    out.push_back(s.particles().position[i].y);
    out.push_back(s.particles().angle[i]);
    out.push_back(s.particles().velocity[i].x);
    out.push_back(s.particles().omega[i]);
  }
  for (double w : s.walls().position) out.push_back(w);
  if (const auto* water = s.find_force<polydem::PorePressure>()) {
    for (double u : water->network().pressure()) out.push_back(u);
    for (double phi : water->network().vapour()) out.push_back(phi);
  }
  return out;
}
}  // namespace

// With and without the inertial cap: at 5/s and 100 kPa these squares shear at an inertial
// number of about 2e-3, so a cap of 1e-3 binds (the rate in force, set at every 100th step, is
// part of the state).
const char* const kCaps[] = {"", " inertial 1e-3"};

TEST_F(DeckTest, ShearResumedFromACheckpointEndsBitIdenticalToTheUninterruptedShear) {
  for (const char* mode :
       {"drained", "undrained constant_volume",
        "undrained cylinder kw 2.2e8 viscosity 1e-3 diameter 450e-6 u0 10e3 remesh 50",
        // With cavitation set (these six squares contract: no pore reaches PV, but the active
        // set's solve runs; PoreNetwork.WaterCavitates... continues a network holding vapour).
        "undrained constant_volume u0 3e3 cavitation 2.999e3",
        "undrained cylinder kw 2.2e8 viscosity 1e-3 diameter 450e-6 u0 3e3 remesh 50 cavitation "
        "2.999e3"})
    for (const std::string cap : kCaps) {
      const std::string what = mode + cap;
      const std::string checkpoint = write_file("placeholder", "") + ".h5";
      run("clear\n" + std::string(kSample) + "consolidate 100e3\n" + mode + "\n" + "restart 300 " +
          checkpoint + "\nshear axial rate 5.0 strain 0.01" + cap + "\n");
      const std::vector<double> uninterrupted = kinematics(sim());
      const long end_step = sim().step();
      // A new engine state from the last checkpoint (written during the shear), then resume.
      run("clear\nread_restart " + checkpoint + "\n");
      ASSERT_TRUE(sim().lab().shearing) << what;
      ASSERT_LT(sim().step(), end_step) << what;
      if (!cap.empty()) EXPECT_LT(sim().lab().axial_rate, 5.0) << what << ": the cap binds";
      run("shear resume\n");
      EXPECT_EQ(sim().step(), end_step) << what;
      EXPECT_EQ(kinematics(sim()), uninterrupted) << what;
      EXPECT_EQ(sim().find_force<polydem::PorePressure>() != nullptr,
                std::string(mode).find("cylinder") != std::string::npos);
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
        "undrained cylinder kw 2.2e8 viscosity 1e-3 diameter 450e-6 u0 10e3 remesh 50",
        // With cavitation set (these six squares contract: no pore reaches PV, but the active
        // set's solve runs; PoreNetwork.WaterCavitates... continues a network holding vapour).
        "undrained constant_volume u0 3e3 cavitation 2.999e3",
        "undrained cylinder kw 2.2e8 viscosity 1e-3 diameter 450e-6 u0 3e3 remesh 50 cavitation "
        "2.999e3"})
    for (const std::string cap : kCaps) {
      const std::string what = mode + cap;
      const std::string start =
          "clear\n" + std::string(kSample) + "consolidate 100e3\n" + mode + "\n";
      const std::string shear = "shear axial rate 5.0 strain ";
      run(start + shear + "0.01" + cap + "\n");
      const std::vector<double> straight = kinematics(sim());
      const long end_step = sim().step();
      // Ended in the same deck, then continued.
      run(start + shear + "0.005" + cap + "\nshear resume strain 0.01\n");
      EXPECT_EQ(sim().step(), end_step) << what;
      EXPECT_EQ(kinematics(sim()), straight) << what;
      EXPECT_FALSE(sim().lab().shearing) << what;
      // Ended, written, read back, continued.
      const std::string ended = write_file("placeholder", "") + ".h5";
      run(start + shear + "0.005" + cap + "\nwrite_restart " + ended + "\n");
      run("clear\nread_restart " + ended + "\nshear resume strain 0.01\n");
      EXPECT_EQ(sim().step(), end_step) << what;
      EXPECT_EQ(kinematics(sim()), straight) << what;
      // From a checkpoint of a shorter shear, past its target.
      const std::string checkpoint = write_file("placeholder", "") + ".h5";
      run(start + "restart 300 " + checkpoint + "\n" + shear + "0.007" + cap + "\n");
      run("clear\nread_restart " + checkpoint + "\n");
      ASSERT_TRUE(sim().lab().shearing) << what;
      run("shear resume strain 0.01\n");
      EXPECT_EQ(sim().step(), end_step) << what;
      EXPECT_EQ(kinematics(sim()), straight) << what;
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

TEST_F(DeckTest, ShearInertialCapSlowsTheShearAndIsReported) {
  run(std::string(kSample) +
      "consolidate 100e3\n"
      "shear axial rate 5.0 strain 0.005 inertial 1e-3\n");
  EXPECT_EQ(sim().lab().shear_max_inertial, 1e-3);
  EXPECT_LT(sim().lab().axial_rate, 5.0);
  EXPECT_GT(sim().lab().axial_rate, 0.05);
  EXPECT_NE(output().find("inertial cap 0.001: the axial rate was below 5 /s at "),
            std::string::npos)
      << output();
  double erate = -1.0;
  ASSERT_TRUE(polydem::thermo_value(sim(), "erate", erate));
  EXPECT_EQ(erate, 0.0) << "no shear runs";
  // The floor: a warning that the inertial number was above the cap.
  run("shear axial rate 5.0 strain 0.0002 inertial 1e-12\n");
  EXPECT_EQ(sim().lab().axial_rate, 5.0 * polydem::kInertialRateFloor);
  EXPECT_NE(output().find("was held at its floor 0.05 /s"), std::string::npos) << output();
  for (const char* bad : {"0", "-1e-3"})
    expect_error("shear axial rate 5.0 strain 0.01 inertial " + std::string(bad) + "\n",
                 "inertial I: the cap on the inertial number must be positive and finite");
  expect_error("shear axial rate 5.0 strain 0.01 inertial nan\n",
               "expected a number for 'inertial', got 'nan'");
}

TEST_F(DeckTest, ARefusedCylinderShearLeavesNoPoreNetwork) {
  run(std::string(kSample) + "consolidate 100e3\n" +
      "undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 450e-6 u0 10e3\n");
  expect_error("shear axial rate 1e9 strain 0.5\n", "shear: ");
  EXPECT_EQ(sim().find_force<polydem::PorePressure>(), nullptr);
}

TEST_F(DeckTest, ParticlesAddedAfterACylinderShearDiscardItsPoreNetwork) {
  run(std::string(kSample) + "consolidate 100e3\n" +
      "undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 450e-6 u0 10e3\n" +
      "shear axial rate 5.0 strain 0.002\n");
  ASSERT_NE(sim().find_force<polydem::PorePressure>(), nullptr);
  // The network persists after the shear, made for these grains: a new one discards it (until
  // 2026-12-25 it stayed, and the next run stopped at 'made for 6 particles, not 7').
  clear_output();
  run("create_particles single sq 0.004 0.004\n");
  EXPECT_EQ(sim().find_force<polydem::PorePressure>(), nullptr);
  EXPECT_NE(output().find("the pore_water force term is discarded: a particle was added"),
            std::string::npos)
      << output();
}

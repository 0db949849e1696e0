// The stress paths from the deck: `consolidate P k0 | ratio K`, `shear ... path ...`, their
// errors with the deck line, the thermo keyword k0, restarts and `shear resume`.
#include <cmath>

#include "analysis/thermo.hpp"
#include "fixture.hpp"
#include "sim/laboratory.hpp"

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
  return out;
}

double keyword(polydem::Simulation& sim, const std::string& name) {
  double v = NAN;
  EXPECT_TRUE(polydem::thermo_value(sim, name, v)) << name;
  return v;
}
}  // namespace

TEST_F(DeckTest, ConsolidateK0HoldsTheWidthAndReportsK0) {
  run(std::string(kSample) + "consolidate 20e3 hold 500\n");
  const double width = sim().boundary().width();
  clear_output();
  run("consolidate 100e3 k0 hold 500\n");
  EXPECT_EQ(sim().boundary().width(), width);
  const double k0 = keyword(sim(), "k0");
  EXPECT_NEAR(k0, keyword(sim(), "wxx") / keyword(sim(), "wyy"), 1e-15);
  EXPECT_NEAR(keyword(sim(), "wyy") / 100e3, 1.0, 0.01);
  EXPECT_NE(output().find("consolidated: "), std::string::npos);
  EXPECT_NE(output().find(", s3/s1 K0 "), std::string::npos) << output();
  EXPECT_EQ(sim().lab().consolidation_ratio, k0);
  EXPECT_EQ(sim().lab().consolidation_pressure, 100e3);
}

TEST_F(DeckTest, ConsolidateRatioEndsAtKAndADrainedShearDefaultsToKP) {
  run(std::string(kSample) + "consolidate 20e3 hold 500\nconsolidate 100e3 ratio 0.6 hold 500\n");
  EXPECT_NEAR(keyword(sim(), "k0") / 0.6, 1.0, 0.01);
  EXPECT_EQ(sim().lab().consolidation_ratio, 0.6);
  run("shear axial rate 5.0 strain 0.002\n");
  EXPECT_EQ(sim().lab().sigma3, 0.6 * 100e3);
}

TEST_F(DeckTest, StressPathsRefuseBadInputWithTheDeckLine) {
  // Each deck starts afresh: the sample, then the command on line 10.
  const std::string s = "clear\n" + std::string(kSample);
  expect_error(s + "consolidate 1e5 ratio 1.5\n",
               R"(test\.in:10: consolidate: ratio K: the stress ratio s3/s1 must be in \(0, 1\])");
  expect_error(s + "consolidate 1e5 ratio 0\n", R"(test\.in:10: consolidate: ratio K: .*got 0\))");
  expect_error(s + "consolidate 1e5 ratio -1\n", R"(test\.in:10: consolidate: ratio K)");
  expect_error(s + "consolidate 1e5 ratio\n",
               R"(test\.in:10: consolidate: keyword 'ratio' needs 1 value)");
  expect_error(s + "consolidate 1e5 ratio abc\n", R"(test\.in:10: consolidate: expected a number)");
  expect_error(s + "consolidate 1e5 k0 ratio 0.5\n",
               R"(test\.in:10: consolidate: k0 and ratio exclude each other)");
  expect_error(s + "consolidate 1e5 k0 0.5\n",
               R"(test\.in:10: consolidate: unknown keyword '0.5')");
  expect_error(s + "shear axial rate 1 strain 0.01 sigma3 1e5 path sideways\n",
               R"(test\.in:10: shear: unknown path 'sideways': compression, extension or )"
               R"(constant_p)");
  expect_error(s + "shear axial rate 1 strain 0.01 path\n",
               R"(test\.in:10: shear: keyword 'path' needs 1 value)");
  expect_error(s + "shear axial rate 1 strain 0.01 path constant_p sigma3 1e5\n",
               R"(test\.in:10: shear: 'sigma3' has no meaning on path constant_p)");
  expect_error(s + "undrained constant_volume\nshear axial rate 1 strain 0.01 path constant_p\n",
               R"(test\.in:11: shear: path constant_p is a drained path)");
  // A sample that does not press on its walls has no p0 to hold.
  expect_error(
      s + "shear axial rate 1 strain 0.01 path constant_p\n",
      R"(test\.in:10: shear: a constant_p shear needs a sample that presses on its walls)");
}

TEST_F(DeckTest, ExtensionMovesTheAxialWallsApartToMinusS) {
  run(std::string(kSample) + "consolidate 100e3\n");
  const double h0 = sim().boundary().height();
  run("shear axial rate 5.0 strain 0.01 path extension\n");
  const double ea = keyword(sim(), "ea");
  EXPECT_LE(ea, -0.01);
  EXPECT_GT(ea, -0.0101);
  EXPECT_GT(sim().boundary().height(), h0);
  EXPECT_EQ(sim().lab().sigma3, 100e3);
  EXPECT_NE(output().find("sheared (drained, extension) to axial strain -0.01"), std::string::npos)
      << output();
}

// A checkpoint written during an extension (drained and at constant volume) or a constant_p
// shear resumes to the same state bit for bit; the path and p0
// come from the file.
TEST_F(DeckTest, StressPathShearsResumeBitIdenticalFromACheckpoint) {
  for (const std::string path : {" path extension", " path constant_p"}) {
    for (const std::string mode : {"drained", "undrained constant_volume"}) {
      if (path == " path constant_p" && mode != "drained") continue;
      const std::string what = mode + path;
      const std::string checkpoint = write_file("placeholder", "") + ".h5";
      run("clear\n" + std::string(kSample) + "consolidate 100e3\n" + mode + "\nrestart 300 " +
          checkpoint + "\nshear axial rate 5.0 strain 0.01" + path + "\n");
      const std::vector<double> uninterrupted = kinematics(sim());
      const long end_step = sim().step();
      const double p0 = sim().lab().mean_stress0;
      run("clear\nread_restart " + checkpoint + "\n");
      ASSERT_TRUE(sim().lab().shearing) << what;
      ASSERT_LT(sim().step(), end_step) << what;
      EXPECT_EQ(polydem::shear_path_name(sim().lab().shear_path), path.substr(6)) << what;
      EXPECT_EQ(sim().lab().mean_stress0, p0) << what;
      // The rate in force unloads the axis in extension; the inertial number is its magnitude's.
      EXPECT_EQ(keyword(sim(), "erate"), path == " path extension" ? -5.0 : 5.0) << what;
      EXPECT_GT(keyword(sim(), "inertial"), 0.0) << what;
      run("shear resume\n");
      EXPECT_EQ(sim().step(), end_step) << what;
      EXPECT_EQ(kinematics(sim()), uninterrupted) << what;
    }
  }
}

TEST_F(DeckTest, ConsolidationRatioAndPathSurviveARestart) {
  const std::string file = write_file("placeholder", "") + ".h5";
  run(std::string(kSample) + "consolidate 20e3 hold 500\nconsolidate 100e3 ratio 0.6 hold 500\n" +
      "shear axial rate 5.0 strain 0.002 path constant_p\nwrite_restart " + file + "\n");
  const polydem::Laboratory before = sim().lab();
  run("clear\nread_restart " + file + "\n");
  EXPECT_EQ(sim().lab().consolidation_ratio, 0.6);
  EXPECT_EQ(sim().lab().shear_path, polydem::ShearPath::ConstantMean);
  EXPECT_EQ(sim().lab().mean_stress0, before.mean_stress0);
  EXPECT_GT(before.mean_stress0, 0.0);
  // An ended constant_p shear goes on to a larger strain on its path.
  run("shear resume strain 0.004\n");
  EXPECT_GE(keyword(sim(), "ea"), 0.004);
}

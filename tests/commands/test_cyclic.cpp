// `cyclic`: stress- and strain-controlled cyclic loading (sim/cyclic_stage.cpp), its errors with
// the deck line, its keywords, restarts and `cyclic resume`, and the water of the cylinder method.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "analysis/thermo.hpp"
#include "fixture.hpp"
#include "sim/laboratory.hpp"

namespace {
// Six 2 mm squares (time step about 2e-6 s: a cycle of 0.002 s is some 1000 steps).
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

TEST_F(DeckTest, CyclicRefusesBadInputWithTheDeckLine) {
  const std::string s = "clear\n" + std::string(kSample) + "consolidate 1e5 hold 200\n";
  expect_error(s + "cyclic stress period 0.002\n",
               R"(test\.in:11: cyclic: give one of qamp Q and csr CSR)");
  expect_error(s + "cyclic stress csr 0.1 qamp 1e4 period 0.002\n",
               R"(test\.in:11: cyclic: give one of qamp Q and csr CSR)");
  expect_error(s + "cyclic stress csr 0.1\n", R"(test\.in:11: cyclic: 'period' is required)");
  expect_error(s + "cyclic stress csr 0.1 period -1\n",
               R"(test\.in:11: cyclic: period T must be positive and finite \(got -1\))");
  expect_error(s + "cyclic stress csr 0.1 period 0.002 cycles 0\n",
               R"(test\.in:11: cyclic: cycles N must be 1 or more)");
  expect_error(s + "cyclic stress csr -0.1 period 0.002\n", R"(test\.in:11: cyclic: csr must be)");
  expect_error(s + "cyclic stress csr 0.1 period 0.002 ru -1\n",
               R"(test\.in:11: cyclic: ru must be 0)");
  expect_error(s + "cyclic stress csr 0.1 period 0.002 da 1.5\n",
               R"(test\.in:11: cyclic: da must be 0)");
  expect_error(s + "cyclic strain 0.8 period 0.002\n",
               R"(test\.in:11: cyclic: the axial strain amplitude must be in \(0, 0.5\))");
  expect_error(s + "cyclic strain period 0.002\n", R"(test\.in:11: cyclic: expected a number)");
  expect_error(s + "cyclic strain 0.01 period 0.002 qamp 5\n",
               R"(test\.in:11: cyclic: 'qamp' has no meaning in a strain-controlled)");
  expect_error(s + "cyclic sideways\n", R"(test\.in:11: cyclic: expected 'stress', 'strain')");
  expect_error(s + "cyclic stress csr 0.1 period 0.002 pariod 1\n",
               R"(test\.in:11: cyclic: unknown keyword 'pariod')");
  expect_error(s + "cyclic resume\n", R"(test\.in:11: cyclic: no cyclic test to resume)");
  expect_error(s + "undrained constant_volume\ncyclic stress csr 0.1 period 0.002 sigma3 1e5\n",
               R"(test\.in:12: cyclic: 'sigma3' has no meaning in an undrained cyclic test)");
}

// Stress control: the axial wall stress follows wxx + q(t); after N cycles the test ends with the
// count in the log line, the keywords cycle and phase say where it is.
TEST_F(DeckTest, CyclicStressRunsItsCyclesAndSaysSo) {
  run(std::string(kSample) + "consolidate 1e5 hold 200\ndrained\n" +
      "cyclic stress csr 0.1 period 0.002 cycles 3\n");
  EXPECT_NEAR(keyword(sim(), "cycle"), 3.0, 0.01);
  EXPECT_GE(keyword(sim(), "cycle"), 3.0);
  EXPECT_LT(keyword(sim(), "phase"), 0.01);
  EXPECT_EQ(keyword(sim(), "ncycliq"), 0.0);
  EXPECT_FALSE(sim().lab().cyclic.running);
  EXPECT_NEAR(sim().lab().cyclic.q_amp, 2.0 * 0.1 * sim().lab().cyclic.mean_stress0, 1e-9);
  EXPECT_NE(output().find("cyclic: drained, q = 0 + "), std::string::npos) << output();
  EXPECT_NE(output().find("; no liquefaction criterion reached"), std::string::npos);
}

// Strain control: ea = A sin(2 pi t / T) to the step (its extremes within 1e-4 of A), and the
// double-amplitude criterion ends the test when 2 A reaches it.
TEST_F(DeckTest, CyclicStrainFollowsTheSineAndMeetsTheDoubleAmplitudeCriterion) {
  run(std::string(kSample) + "consolidate 1e5 hold 200\ndrained\nthermo 1\n" +
      "thermo_style custom step ea\nthermo_modify format float %.17g\n" +
      "cyclic strain 0.002 period 0.002 cycles 2 da 0\n");
  double ea_max = 0.0, ea_min = 0.0;
  long rows = 0;
  std::istringstream lines(output());
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    double step, ea;
    if (!(words >> step >> ea) || !(words >> std::ws).eof()) continue;
    ea_max = std::max(ea_max, ea);
    ea_min = std::min(ea_min, ea);
    ++rows;
  }
  EXPECT_GT(rows, 1000);
  EXPECT_NEAR(ea_max / 0.002, 1.0, 1e-4);
  EXPECT_NEAR(ea_min / -0.002, 1.0, 1e-4);
  EXPECT_EQ(sim().lab().cyclic.criterion, 0);
  run("thermo 0\n");
  clear_output();
  run("consolidate 1e5 hold 200\ncyclic strain 0.004 period 0.002 cycles 5 da 0.006\n");
  EXPECT_EQ(sim().lab().cyclic.criterion, 2);
  // 2 A sin reaches 0.006 = 0.75 of 2 A: past the first peak (0.25), in the trough's approach.
  EXPECT_GT(keyword(sim(), "ncycliq"), 0.5);
  EXPECT_LT(keyword(sim(), "ncycliq"), 1.0);
  EXPECT_NE(output().find("liquefied (double-amplitude axial strain >= 0.006) at cycle"),
            std::string::npos)
      << output();
}

// A checkpoint written during a cyclic test (stress or strain controlled, drained or at
// constant volume) resumes to the same state bit for bit.
TEST_F(DeckTest, CyclicResumedFromACheckpointEndsBitIdentical) {
  for (const std::string load :
       {"stress csr 0.1 period 0.002 cycles 2", "strain 0.002 period 0.002 cycles 2 da 0"})
    for (const std::string mode : {"drained", "undrained constant_volume"}) {
      const std::string what = load + ", " + mode;
      const std::string checkpoint = write_file("placeholder", "") + ".h5";
      run("clear\n" + std::string(kSample) + "consolidate 1e5 hold 200\n" + mode +
          "\nrestart 700 " + checkpoint + "\ncyclic " + load + "\n");
      const std::vector<double> uninterrupted = kinematics(sim());
      const long end_step = sim().step();
      run("clear\nread_restart " + checkpoint + "\n");
      ASSERT_TRUE(sim().lab().cyclic.running) << what;
      ASSERT_LT(sim().step(), end_step) << what;
      run("cyclic resume\n");
      EXPECT_EQ(sim().step(), end_step) << what;
      EXPECT_EQ(kinematics(sim()), uninterrupted) << what;
      EXPECT_FALSE(sim().lab().cyclic.running);
    }
}

// The cylinder method: the sealed sample's water is the same on every row over three cycles
// (the criteria off: these six squares reach u / s3'0 = 0.95 in the second cycle).
TEST_F(DeckTest, CyclicCylinderConservesTheWater) {
  run(std::string(kSample) + "consolidate 1e5 hold 200\n" +
      "undrained cylinder kw 2.2e8 viscosity 1e-3 diameter 450e-6 u0 10e3 remesh 50\n" +
      "thermo 100\nthermo_style custom step water u cycle\nthermo_modify format float %.17g\n" +
      "cyclic stress csr 0.1 period 0.002 cycles 3 ru 0 da 0\n");
  std::vector<double> water;
  // The rows after the cyclic test's header (the consolidation's have as many columns).
  const std::string text = output();
  std::istringstream lines(text.substr(text.find("step water u cycle")));
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    double step, w, u, cycle;
    if (words >> step >> w >> u >> cycle && (words >> std::ws).eof()) water.push_back(w);
  }
  ASSERT_GT(water.size(), 10u);
  for (double w : water) EXPECT_NEAR(w, water.front(), 1e-12 * water.front());
  EXPECT_GE(keyword(sim(), "cycle"), 3.0);
}

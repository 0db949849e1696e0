#include <sstream>

#include "fixture.hpp"

TEST_F(DeckTest, ThermoPrintsRowsEveryNStepsAndTheLast) {
  run("shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n"
      "material steel density 7800 kn 1.0e8 ks 5.0e7 friction 0.0\n"
      "create_particles single sq 0 0\n"
      "thermo 40\n"
      "thermo_style custom step ke\n"
      "run 100\n");
  std::istringstream lines(output());
  std::string line;
  std::vector<long> steps;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    long step;
    double ke;
    if (words >> step >> ke && words.eof()) steps.push_back(step);
  }
  EXPECT_EQ(steps, (std::vector<long>{0, 40, 80, 100}));
  expect_error("thermo -1\n", "non-negative");
}

namespace {

const char* const kLabSample =
    "units si\n"
    "shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3\n"
    "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
    "contact linear damping local 0.7\n"
    "walls box 0 0.008 0 0.008\n"
    "create_particles random 6 shapes sq material m seed 3\n"
    "timestep auto 0.1\n";

}  // namespace

TEST_F(DeckTest, ThermoByStrainWritesTheFirstStepPastEachMultipleDuringAShear) {
  const std::string table = write_file("placeholder", "") + ".table";
  run(std::string(kLabSample) + "thermo strain 0.002\nthermo_style custom step ea\n" +
      "thermo_modify table " + table + "\nconsolidate 100e3\n" +
      "shear axial rate 5.0 strain 0.01\n");
  const double strain_per_step = 5.0 * sim().timestep();
  std::ifstream in(table);
  std::string line;
  std::getline(in, line);  // header
  std::vector<double> shear_strains;
  int consolidation_rows = 0;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    long step;
    double ea;
    std::string stage;
    ASSERT_TRUE(words >> step >> ea >> stage) << line;
    if (stage == "shear")
      shear_strains.push_back(ea);
    else
      ++consolidation_rows;
  }
  // The consolidation (ea stays 0) has only its first and last rows.
  EXPECT_EQ(consolidation_rows, 2);
  // The shear: 0.002, 0.004, ..., each the first step at or past the multiple; the last is
  // the end of the shear at 0.01.
  ASSERT_EQ(shear_strains.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    const double multiple = 0.002 * static_cast<double>(k + 1);
    EXPECT_GE(shear_strains[k], multiple - 1e-12) << k;
    EXPECT_LT(shear_strains[k], multiple + 1.5 * strain_per_step) << k;
  }
  expect_error("thermo strain 0\n", R"(the strain interval must be in \(0, 1\))");
  expect_error("thermo strain x\n", "expected a number for 'DE', got 'x'");
  expect_error("thermo strain\n", R"(expected 2 arguments: thermo N \| thermo strain DE)");
}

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

#include <sstream>

#include "fixture.hpp"

TEST_F(DeckTest, ThermoStyleSetsColumnsAndRejectsUnknownKeywords) {
  run("thermo_style custom step time ke px py ncontacts cn ufr\n"
      "run 0\n");
  EXPECT_NE(output().find("ncontacts"), std::string::npos);
  expect_error("thermo_style custom step kinetic\n", "unknown thermo keyword 'kinetic'");
  expect_error("thermo_style one step\n", "thermo style 'one' is unknown");
}

TEST_F(DeckTest, ThermoStyleUnknownKeywordListsTheKeywordsAndSuggestsTheClosest) {
  expect_error("thermo_style custom step ncontact\n",
               R"(unknown thermo keyword 'ncontact' \(available: .*ke, .*ncontacts, .*v_NAME; )"
               R"(did you mean 'ncontacts'\?\))");
  expect_error("thermo_style custom step ke step\n", "thermo keyword 'step' given twice");
}

TEST_F(DeckTest, ThermoStyleVariableColumnsShowEqualStyleVariablesWhenTheRowIsWritten) {
  run("shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n"
      "material steel density 7800 kn 1.0e8 ks 5.0e7 friction 0.0\n"
      "create_particles single sq 0 0\n"
      "thermo 5\n"
      "variable twice equal 2*step\n"
      "thermo_style custom step v_twice\n"
      "run 10\n");
  std::istringstream lines(output());
  std::vector<std::pair<long, double>> rows;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    long step;
    double twice;
    if (words >> step >> twice && words.eof()) rows.emplace_back(step, twice);
  }
  EXPECT_EQ(rows, (std::vector<std::pair<long, double>>{{0, 0.0}, {5, 10.0}, {10, 20.0}}));
  EXPECT_NE(output().find("v_twice"), std::string::npos);
  expect_error("thermo_style custom step v_nothing\nrun 1\n",
               R"(run: thermo keyword 'v_nothing': no variable 'nothing')");
  expect_error("variable list index a b\nthermo_style custom step v_list\nrun 1\n",
               "variable 'list' is index-style, not equal-style");
}

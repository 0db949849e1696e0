#include "fixture.hpp"

TEST_F(DeckTest, ThermoStyleSetsColumnsAndRejectsUnknownKeywords) {
  run("thermo_style custom step time ke px py ncontacts cn ufr\n"
      "run 0\n");
  EXPECT_NE(output().find("ncontacts"), std::string::npos);
  expect_error("thermo_style custom step kinetic\n", "unknown thermo keyword 'kinetic'");
  expect_error("thermo_style one step\n", "thermo style 'one' is unknown");
}

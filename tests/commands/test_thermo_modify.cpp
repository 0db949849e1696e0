#include <fstream>

#include "fixture.hpp"

TEST_F(DeckTest, ThermoModifyTableWritesHeaderAndRows) {
  const std::string path = write_file("placeholder", "") + ".table";
  run("thermo 5\n"
      "thermo_style custom step time\n"
      "thermo_modify table " +
      path +
      "\n"
      "run 10\n");
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  EXPECT_NE(header.find("step"), std::string::npos);
  EXPECT_NE(header.find("time"), std::string::npos);
  int rows = 0;
  while (std::getline(in, row)) ++rows;
  EXPECT_EQ(rows, 3);  // steps 0, 5, 10
  expect_error("thermo_modify colour red\n", "unknown keyword 'colour'");
}

#include <filesystem>

#include "fixture.hpp"

namespace {

const char* const kSetup =
    "shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n"
    "material steel density 7800 kn 1.0e8 ks 5.0e7 friction 0.5\n"
    "walls box -0.01 0.01 -0.01 0.01\n"
    "create_particles single sq 0 0\n"
    "create_particles single sq 0.00199 0\n"
    "set particle 1 vx 0.5\n";

}  // namespace

TEST_F(DeckTest, ReadRestartContinuesExactlyWhereTheRunWas) {
  const std::string dir = std::filesystem::path(write_file("x", "")).parent_path().string();
  run(std::string(kSetup) + "run 30\nwrite_restart " + dir + "/a.h5\nrun 30\n");
  const std::vector<polydem::Vec2> expected = sim().particles().position;
  run("clear\nread_restart " + dir + "/a.h5\n");
  EXPECT_EQ(sim().step(), 30);
  EXPECT_TRUE(sim().walls().active);
  EXPECT_NE(output().find("Read restart file " + dir + "/a.h5: step 30, 2 particles"),
            std::string::npos)
      << output();
  run("run 30\n");
  EXPECT_EQ(sim().particles().position, expected);
}

TEST_F(DeckTest, ReadRestartWithStarTakesTheLatestCheckpoint) {
  const std::string dir = std::filesystem::path(write_file("x", "")).parent_path().string();
  run(std::string(kSetup) + "restart 10 " + dir + "/ck.*.h5\nrun 30\nclear\n" + "read_restart " +
      dir + "/ck.*.h5\n");
  EXPECT_EQ(sim().step(), 30);
  EXPECT_EQ(sim().particles().size(), 2u);
}

TEST_F(DeckTest, ReadRestartErrorsNameTheFile) {
  expect_error("read_restart missing.h5\n",
               R"(test\.in:1: read_restart: restart file 'missing\.h5' does not exist)");
  const std::string text = write_file("deck.txt", "run 10\n");
  expect_error("read_restart " + text + "\n", "restart file '.*deck\\.txt' is not an HDF5 file");
  expect_error("read_restart nothing/ck.*.h5\n", "no restart file matches 'nothing/ck\\.\\*\\.h5'");
  expect_error("read_restart\n", "expected 1 argument: read_restart FILE");
}

TEST_F(DeckTest, EveryKeywordIsCurrentRightAfterReadRestart) {
  const std::string dir = std::filesystem::path(write_file("x", "")).parent_path().string();
  run("units si\n"
      "shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3\n"
      "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
      "contact linear damping local 0.7\n"
      "walls box 0 0.008 0 0.008\n"
      "create_particles random 6 shapes sq material m seed 3\n"
      "thermo 0\n"
      "consolidate 100e3\n"
      "write_restart " +
      dir + "/c.h5\nrun 0\n");
  // The values of the saved state, evaluated by `run 0` at the saved positions.
  const std::vector<std::string> names = {"ncontacts", "cn", "wxx", "wyy", "p", "q", "ufr"};
  std::vector<double> saved;
  for (const std::string& name : names) saved.push_back(interpreter().evaluate(name));
  ASSERT_GT(saved[0], 0.0);
  ASSERT_GT(saved[2], 0.0);
  run("clear\nread_restart " + dir + "/c.h5\n");
  for (std::size_t k = 0; k < names.size(); ++k)
    EXPECT_EQ(interpreter().evaluate(names[k]), saved[k]) << names[k];
  // So an expression of forces works at once (it divided by zero before).
  EXPECT_EQ(interpreter().evaluate("q/p"), saved[5] / saved[4]);
}

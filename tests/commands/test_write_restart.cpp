#include <sys/stat.h>

#include <filesystem>

#include "fixture.hpp"
#include "io/restart.hpp"

TEST_F(DeckTest, WriteRestartSavesTheStateAndReplacesStarByStep) {
  const std::string dir = std::filesystem::path(write_file("x", "")).parent_path().string();
  run("shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n"
      "material steel density 7800 kn 1.0e8 ks 5.0e7 friction 0.5\n"
      "create_particles single sq 0 0\n"
      "set particle 1 vx 1.0\n"
      "run 10\n"
      "write_restart " +
      dir + "/sub/state.*.h5\n");
  const std::string file = dir + "/sub/state.10.h5";
  ASSERT_TRUE(std::filesystem::exists(file));
  EXPECT_NE(output().find("Wrote restart file " + file + " at step 10 (1 particles)"),
            std::string::npos)
      << output();
  polydem::Simulation back(log());
  polydem::read_restart(back, file);
  EXPECT_EQ(back.step(), 10);
  EXPECT_EQ(back.particles().position, sim().particles().position);
  EXPECT_EQ(back.particles().velocity, sim().particles().velocity);
}

TEST_F(DeckTest, WriteRestartErrors) {
  expect_error("write_restart\n", R"(test\.in:1: write_restart: expected 1 argument)");
  expect_error("write_restart a.h5 b.h5\n", "unexpected argument 'b.h5'");
  // No temporary can be made (its name is too long for the file system): the error names the
  // file.
  const std::string dir = std::filesystem::path(write_file("x", "")).parent_path().string();
  expect_error("write_restart " + dir + "/" + std::string(250, 't') + "\n",
               "cannot create restart file '.*ttt'");
}

// A device or a pipe in the place of the file is refused before anything is written: the
// atomic rename would replace it (as root, /dev/null itself) by the restart file.
TEST_F(DeckTest, WriteRestartRefusesToReplaceAFileThatIsNotARegularOne) {
  const std::string dir = std::filesystem::path(write_file("y", "")).parent_path().string();
  const std::string fifo = dir + "/pipe.h5";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  expect_error("write_restart " + fifo + "\n",
               "write_restart: '.*pipe\\.h5' is not a regular file \\(a device, a pipe or a "
               "socket\\)");
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find("pipe.h5.tmp"), std::string::npos) << entry.path();
  std::filesystem::create_directories(dir + "/folder.h5");
  expect_error("write_restart " + dir + "/folder.h5\n", "'.*folder\\.h5' is a folder");
}

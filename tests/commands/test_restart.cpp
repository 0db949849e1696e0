#include <filesystem>

#include "fixture.hpp"
#include "io/restart_writer.hpp"

namespace {

const char* const kOne =
    "shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n"
    "material steel density 7800 kn 1.0e8 ks 5.0e7 friction 0.5\n"
    "create_particles single sq 0 0\n";

}  // namespace

TEST_F(DeckTest, RestartWritesACheckpointEveryNSteps) {
  const std::string dir = std::filesystem::path(write_file("x", "")).parent_path().string();
  run(std::string(kOne) + "restart 10 " + dir + "/ck.*.h5\nrun 25\n");
  EXPECT_FALSE(std::filesystem::exists(dir + "/ck.0.h5"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/ck.10.h5"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/ck.20.h5"));
  run("restart 0\nrun 10\n");  // off: nothing at step 30
  EXPECT_FALSE(std::filesystem::exists(dir + "/ck.30.h5"));
  EXPECT_EQ(sim().find_writer(polydem::RestartWriter::kId), nullptr);
}

TEST_F(DeckTest, RestartToOneFileKeepsOnlyTheLastCheckpoint) {
  const std::string dir = std::filesystem::path(write_file("x", "")).parent_path().string();
  run(std::string(kOne) + "restart 10 " + dir + "/ck.h5\nrun 25\n");
  EXPECT_TRUE(std::filesystem::exists(dir + "/ck.h5"));
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find("ck.h5.tmp"), std::string::npos) << entry.path();
  run("clear\nread_restart " + dir + "/ck.h5\n");
  EXPECT_EQ(sim().step(), 20);
}

TEST_F(DeckTest, RestartRejectsBadArguments) {
  expect_error("restart 10\n", R"(test\.in:1: restart: expected 2 arguments: restart N FILE)");
  expect_error("restart -1 ck.h5\n", "restart interval N must be non-negative");
  expect_error("restart 0 ck.h5\n", "unexpected argument 'ck.h5'");
  expect_error("restart 10 a.h5 b.h5\n", "unexpected argument 'b.h5'");
  expect_error("restart often ck.h5\n", "expected an integer for 'N', got 'often'");
}

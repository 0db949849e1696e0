// Restart files on a full disk (a file size limit, which fails a write with EFBIG the way a
// full disk fails it with ENOSPC): `write_restart` and the checkpoints of `restart N FILE`
// stop the deck with a clear error naming the file, exit 1, keep the previous file intact,
// leave no temporary file and do not crash at exit (before: a segmentation fault inside
// HDF5's shutdown, an HDF5 file object having been left open by the failed write).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "file_size_limit.hpp"
#include "run_polydem.hpp"

using polydem_test::ProcessResult;
using polydem_test::read_text;
using polydem_test::run_polydem;
using polydem_test::run_polydem_with_file_limit;
using polydem_test::ScratchDirectory;

namespace {

const char* const kSample =
    "shape sq vertices -0.0005 -0.0005 0.0005 -0.0005 0.0005 0.0005 -0.0005 0.0005\n"
    "material sand density 2650 kn 2e8 ks 1e8 friction 0.5\n"
    "walls box 0 0.02 0 0.02\n"
    "create_particles random 100 shapes sq material sand seed 1\n"
    "thermo 0\n";

// A restart of this sample is about 80 kB; the limit lets polydem start but not write it.
constexpr rlim_t kLimit = 16 * 1024;

void expect_clean_failure(const ProcessResult& result, const std::string& message_regex) {
  EXPECT_FALSE(result.signaled) << "killed by signal " << result.signal << "\n" << result.err;
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_TRUE(std::regex_match(result.err, std::regex("ERROR: " + message_regex + "\n")))
      << "stderr: " << result.err;
}

}  // namespace

TEST(FullDisk, WriteRestartFailsCleanlyAndKeepsTheOldFile) {
  ScratchDirectory dir;
  std::ofstream(dir / "in.first") << kSample << "write_restart state.h5\n";
  ASSERT_EQ(run_polydem({"-in", "in.first", "-log", "none"}, dir).exit_code, 0);
  const std::string old_file = read_text(dir / "state.h5");
  ASSERT_GT(old_file.size(), 2 * kLimit);

  std::ofstream(dir / "in.second") << kSample << "run 10\nwrite_restart state.h5\nprint never\n";
  const ProcessResult result =
      run_polydem_with_file_limit({"-in", "in.second", "-log", "none"}, dir, kLimit);
  expect_clean_failure(
      result, R"(in\.second:7: write_restart: cannot write restart file 'state\.h5\.tmp': )"
              R"(File too large \(the old 'state\.h5' is kept\))");
  EXPECT_EQ(result.out.find("never"), std::string::npos);
  EXPECT_EQ(read_text(dir / "state.h5"), old_file) << "the old restart is intact";
  EXPECT_FALSE(std::filesystem::exists(dir / "state.h5.tmp")) << "no temporary is left";
}

TEST(FullDisk, CheckpointFailsCleanlyAndKeepsThePreviousCheckpoint) {
  ScratchDirectory dir;
  std::ofstream(dir / "in.first") << kSample << "restart 5 ckpt.h5\nrun 5\n";
  ASSERT_EQ(run_polydem({"-in", "in.first", "-log", "none"}, dir).exit_code, 0);
  const std::string previous = read_text(dir / "ckpt.h5");
  ASSERT_GT(previous.size(), 2 * kLimit);

  std::ofstream(dir / "in.second") << kSample << "restart 5 ckpt.h5\nrun 20\n";
  const ProcessResult result =
      run_polydem_with_file_limit({"-in", "in.second", "-log", "none"}, dir, kLimit);
  expect_clean_failure(result,
                       R"(in\.second:7: run: cannot write restart file 'ckpt\.h5\.tmp': File too )"
                       R"(large \(the old 'ckpt\.h5' is kept\))");
  EXPECT_EQ(read_text(dir / "ckpt.h5"), previous);
  EXPECT_FALSE(std::filesystem::exists(dir / "ckpt.h5.tmp"));
}

TEST(FullDisk, ARestartThatFitsIsWrittenUnderTheSameLimit) {
  // The limit is what fails the writes above, not the way polydem is run.
  ScratchDirectory dir;
  std::ofstream(dir / "in.small") << "shape sq regular 4 radius 0.001\n"
                                     "material sand density 2650 kn 2e8 ks 1e8 friction 0.5\n"
                                     "write_restart small.h5\n";
  const ProcessResult result =
      run_polydem_with_file_limit({"-in", "in.small", "-log", "none"}, dir, 256 * 1024);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "small.h5"));
}

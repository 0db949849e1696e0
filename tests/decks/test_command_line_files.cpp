// The executable and the files of its command line: two flags naming one file are refused before
// anything is opened (the matrix of every pair is tests/script/test_command_line_outputs.cpp);
// with partitions, a process count that does not match -partition is reported at once, a sweep
// defined with other values in another partition is refused, and two partitions writing one
// dump and one restart name end cleanly, the last complete write in place.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "run_polydem.hpp"

namespace {

namespace fs = std::filesystem;
using polydem_test::ProcessResult;
using polydem_test::read_text;
using polydem_test::run_polydem;
using polydem_test::ScratchDirectory;

}  // namespace

TEST(CommandLineFiles, TheLogAndTheScreenInOneFileAreRefusedBeforeEitherIsOpened) {
  ScratchDirectory dir;
  std::ofstream(dir / "in.x") << "print hello\n";
  const ProcessResult r =
      run_polydem({"-in", "in.x", "-log", "out.txt", "-screen", "out.txt"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("ERROR: the log file 'out.txt' (-log out.txt) and the screen file "
                       "'out.txt' (-screen out.txt) are one file"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.txt"));
}

#if POLYDEM_HAVE_MPI

TEST(CommandLineFiles, PartitionLogsAndScreensInOneFileAreRefusedBeforeAnyIsOpened) {
  ScratchDirectory dir;
  std::ofstream(dir / "in.x") << "print hello\n";
  const ProcessResult r = polydem_test::run_mpirun(
      2, {"-partition", "2x1", "-in", "in.x", "-plog", "p", "-pscreen", "p"}, dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("the screen file of partition 0 'p.0' (-pscreen p) and the log file of "
                       "partition 0 'p.0' (-plog p) are one file"),
            std::string::npos)
      << r.err;
  for (const char* name : {"p.0", "p.1", "log.polydem", "tmp.polydem.variable"})
    EXPECT_FALSE(fs::exists(dir / name)) << name;
}

TEST(CommandLineFiles, AProcessCountThatDoesNotMatchIsReportedBeforeAnyFileWork) {
  // 999999 partitions on 2 processes: before, the files of 999999 partitions were listed and
  // compared with the deck first (92 s here).
  ScratchDirectory dir;
  std::ofstream(dir / "in.x") << "print hello\n";
  const auto start = std::chrono::steady_clock::now();
  const ProcessResult r =
      polydem_test::run_mpirun(2, {"-partition", "999999x1", "-in", "in.x"}, dir);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("-partition asks for 999999 processes"), std::string::npos) << r.err;
  EXPECT_LT(seconds, 15.0);  // mpirun itself takes 1 to 2 s
  EXPECT_FALSE(fs::exists(dir / "log.polydem"));
}

TEST(CommandLineFiles, ASweepOfOtherLengthInAnotherPartitionIsRefused) {
  ScratchDirectory dir;
  std::ofstream(dir / "in.sweep")
      << "variable p world 0 1\n"
         "if \"${p} == 0\" then \"variable m uloop 4\" else \"variable m uloop 6\"\n"
         "label member\n"
         "print \"member ${m}\" append members.txt\n"
         "next m\n"
         "jump SELF member\n";
  const ProcessResult r =
      polydem_test::run_mpirun(2, {"-partition", "2x1", "-in", "in.sweep"}, dir);
  EXPECT_NE(r.exit_code, 0) << "a member would be lost with exit 0";
  const std::string universe = read_text(dir / "log.polydem");
  EXPECT_NE(universe.find("defined the same sweep (the deck's sweep 1) with"), std::string::npos)
      << universe << r.err;
  EXPECT_NE(universe.find("uloop variable 'm' has "), std::string::npos) << universe;
}

TEST(CommandLineFiles, TwoPartitionsWritingOneDumpAndRestartNameEndCleanly) {
  // Each partition writes a complete file through a temporary of its own and renames it: the
  // last rename wins, no write fails, no temporary is left (before: "cannot rename
  // 'ck.h5.tmp': No such file or directory").
  ScratchDirectory dir;
  std::ofstream(dir / "in.same") << "shape sq vertices 0 0 1 0 1 1 0 1 scale 1e-3\n"
                                    "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
                                    "walls box 0 0.006 0 0.006 kn 1e8\n"
                                    "create_particles random 12 shapes sq material m seed 9\n"
                                    "dump d walls 1 d\n"
                                    "restart 1 ck.h5\n"
                                    "run 200\n"
                                    "write_restart state.h5\n";
  const ProcessResult r = polydem_test::run_mpirun(2, {"-partition", "2x1", "-in", "in.same"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err << read_text(dir / "log.polydem");
  std::ofstream(dir / "in.read") << "read_restart ck.h5\nread_restart state.h5\n";
  EXPECT_EQ(run_polydem({"-in", "in.read", "-log", "none"}, dir).exit_code, 0);
  EXPECT_NE(read_text(dir / "d.pvd").find("</VTKFile>"), std::string::npos);
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
}

#endif

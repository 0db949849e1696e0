// Writers on a full disk: the executable runs with a file-size limit (file_size_limit.hpp:
// RLIMIT_FSIZE, which holds for root too, with SIGXFSZ ignored so that a write beyond it fails
// with EFBIG, as a full disk fails it with ENOSPC). Every writer must stop the run with an error
// naming its file and exit 1 -- never a crash, never exit 0 with a silently truncated file --
// and leave no temporary file behind. `write_restart` and the checkpoints of `restart N FILE`
// also keep the previous file intact and do not crash at exit (before: a segmentation fault
// inside HDF5's shutdown, an HDF5 file object having been left open by the failed write).
#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "file_size_limit.hpp"
#include "run_polydem.hpp"

namespace {

namespace fs = std::filesystem;
using polydem_test::ProcessResult;
using polydem_test::read_text;
using polydem_test::run_polydem;
using polydem_test::run_polydem_with_file_limit;
using polydem_test::ScratchDirectory;

// 40 polygons settling under gravity in a box: many steps, some contacts.
const char* const kSample =
    "shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3\n"
    "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
    "contact linear damping local 0.7\n"
    "walls box 0 0.02 0 0.02\n"
    "create_particles random 40 shapes sq material m seed 5\n"
    "gravity 0 -9.81\n"
    "timestep auto 0.1\n";

void expect_error_exit(const ProcessResult& r, const std::string& message) {
  EXPECT_FALSE(r.signaled) << "killed by signal " << r.signal;
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("ERROR: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
}

void expect_no_temporaries(const fs::path& dir) {
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos)
        << "temporary left: " << entry.path();
}

std::vector<std::vector<std::string>> rows_of(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(read_text(path));
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    rows.emplace_back();
    for (std::string w; words >> w;) rows.back().push_back(w);
  }
  return rows;
}

const char* const kRestartSample =
    "shape sq vertices -0.0005 -0.0005 0.0005 -0.0005 0.0005 0.0005 -0.0005 0.0005\n"
    "material sand density 2650 kn 2e8 ks 1e8 friction 0.5\n"
    "walls box 0 0.02 0 0.02\n"
    "create_particles random 100 shapes sq material sand seed 1\n"
    "thermo 0\n";

// 100 squares in a box. A restart of this sample is about 28 kB; the limit lets polydem start but
// not write it.
constexpr rlim_t kLimit = 8 * 1024;

void expect_clean_failure(const ProcessResult& result, const std::string& message_regex) {
  EXPECT_FALSE(result.signaled) << "killed by signal " << result.signal << "\n" << result.err;
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_TRUE(std::regex_match(result.err, std::regex("ERROR: " + message_regex + "\n")))
      << "stderr: " << result.err;
}

}  // namespace

TEST(FullDisk, ThermoTableStopsTheRunWithItsNameAndKeepsOnlyCompleteRows) {
  ScratchDirectory dir;
  std::ofstream(dir / "in.table") << kSample
                                  << "thermo 10\nthermo_style custom step time ke ncontacts "
                                     "cn ufr wxx wyy\nthermo_modify table out/t.txt\nrun 20000\n";
  const auto r = run_polydem_with_file_limit({"-in", "in.table", "-log", "none", "-screen", "none"},
                                             dir, 16384);
  expect_error_exit(r, "cannot write thermo table 'out/t.txt'");
  const auto rows = rows_of(dir / "out/t.txt");
  ASSERT_GT(rows.size(), 10u);
  for (const auto& row : rows) EXPECT_EQ(row.size(), rows.front().size()) << "a cut row";
  EXPECT_LE(fs::file_size(dir / "out/t.txt"), 16384u);
}

namespace {

// The log and the screen file (-log FILE, -screen FILE): a run of kSample that writes more rows
// than the limit lets through must stop with the file's name.
void expect_output_file_stops_the_run(const std::string& option, const std::string& message) {
  ScratchDirectory dir;
  std::ofstream(dir / "in.rows") << kSample
                                 << "thermo 10\nthermo_style custom step time ke ncontacts\n"
                                    "run 20000\n";
  std::vector<std::string> args{"-in", "in.rows", "-log", "none", "-screen", "none"};
  for (std::size_t k = 0; k + 1 < args.size(); ++k)
    if (args[k] == option) args[k + 1] = "out.txt";
  expect_error_exit(run_polydem_with_file_limit(args, dir, 16384), message);
}

}  // namespace

TEST(FullDisk, LogStopsTheRunWithItsName) {
  expect_output_file_stops_the_run("-log", "cannot write log file 'out.txt'");
}

TEST(FullDisk, PrintToAFileStopsWithItsName) {
  ScratchDirectory dir;
  std::string deck =
      "label again\nvariable i loop 2000\n"
      "print \"a line of some forty characters, row ${i}\" append out/p.txt "
      "screen no\nnext i\njump SELF again\n";
  std::ofstream(dir / "in.print") << deck;
  const auto r = run_polydem_with_file_limit({"-in", "in.print", "-log", "none", "-screen", "none"},
                                             dir, 16384);
  expect_error_exit(r, "cannot write to 'out/p.txt'");
}

TEST(FullDisk, ScreenFileThatFillsUpIsAnErrorNotExitZero) {
  expect_output_file_stops_the_run("-screen", "cannot write the screen output to 'out.txt'");
}

TEST(FullDisk, DumpStopsTheRunWithoutATruncatedSnapshotOrCollection) {
  ScratchDirectory dir;
  // A snapshot of one particle (about 6 kB) fits the limit; one of 40 particles does not.
  std::ofstream(dir / "in.dump") << "shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3\n"
                                    "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
                                    "create_particles single sq 0 0\n"
                                    "dump d particles 10 out/d\nrun 0\n"
                                    "create_particles random 40 shapes sq material m seed 5 "
                                    "region 0.01 0.03 0 0.02\nrun 10\n";
  const auto r =
      run_polydem_with_file_limit({"-in", "in.dump", "-log", "none", "-screen", "none"}, dir, 9000);
  expect_error_exit(r, "cannot write VTK file 'out/d_0000000010.vtp': File too large\n");
  EXPECT_FALSE(fs::exists(dir / "out/d_0000000010.vtp"));
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((dir / "out/d_0000000000.vtp").c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 1) << "the earlier snapshot is intact";
  EXPECT_NE(read_text(dir / "out/d.pvd").find("d_0000000000.vtp"), std::string::npos);
  expect_no_temporaries(dir);
}

TEST(FullDisk, DumpCollectionThatNoLongerFitsKeepsItsLastCompleteVersion) {
  ScratchDirectory dir;
  // The walls snapshots are small (about 4.4 kB); the .pvd grows by one line per snapshot
  // until it no longer fits.
  std::ofstream(dir / "in.pvd") << kSample << "dump w walls 1 out/w\nrun 200\n";
  const auto r =
      run_polydem_with_file_limit({"-in", "in.pvd", "-log", "none", "-screen", "none"}, dir, 6000);
  expect_error_exit(r, "cannot write ParaView collection 'out/w.pvd'");
  const std::string pvd = read_text(dir / "out/w.pvd");
  EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos) << "the collection is complete";
  expect_no_temporaries(dir);
}

TEST(CollidingFiles, LogFileThatIsTheInputDeckIsRefusedAndTheDeckKept) {
  ScratchDirectory dir;
  const std::string deck = "print hello\n";
  std::ofstream(dir / "d.in") << deck;
  for (const std::string& log : {"d.in", "./d.in"}) {
    const auto r = run_polydem({"-in", "d.in", "-log", log}, dir);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("ERROR: the log file '" + log + "' is the input deck (d.in)"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(read_text(dir / "d.in"), deck);
  }
}

// Every file the command line opens for writing is checked against the deck, not the log
// alone: -screen, and with -partition the partitions' files (d.0 is partition 0's log of
// -log d). Checked before anything is opened, so the deck is intact.
TEST(CollidingFiles, ScreenFileThatIsTheInputDeckIsRefusedAndTheDeckKept) {
  ScratchDirectory dir;
  const std::string deck = "print hello\n";
  std::ofstream(dir / "d.in") << deck;
  const auto r = run_polydem({"-in", "d.in", "-screen", "./d.in", "-log", "none"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("ERROR: the screen file './d.in' is the input deck (d.in)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(read_text(dir / "d.in"), deck);
#if POLYDEM_HAVE_MPI
  std::ofstream(dir / "d.0") << deck;
  for (const std::vector<std::string>& flags :
       {std::vector<std::string>{"-log", "d"}, {"-plog", "d"}, {"-pscreen", "d"}}) {
    std::vector<std::string> args = {"-partition", "1x1", "-in", "d.0"};
    args.insert(args.end(), flags.begin(), flags.end());
    const auto p = run_polydem(args, dir);
    EXPECT_EQ(p.exit_code, 1) << flags[0];
    EXPECT_NE(p.err.find("of partition 0 'd.0' is the input deck (d.0)"), std::string::npos)
        << flags[0] << ": " << p.err;
    EXPECT_EQ(read_text(dir / "d.0"), deck) << flags[0];
  }
#endif
}

// A deck cannot read what polydem is writing: the log (an empty file once opened), the screen
// file, the thermo table. include and jump say so instead of running nothing.
TEST(CollidingFiles, IncludeOfAFileBeingWrittenIsRefused) {
  ScratchDirectory dir;
  std::ofstream(dir / "inc.in") << "print 'from include'\n";
  std::ofstream(dir / "main.in") << "include inc.in\n";
  auto r = run_polydem({"-in", "main.in", "-log", "inc.in"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("main.in:1: include: include file 'inc.in' is the log file, which polydem "
                       "is writing"),
            std::string::npos)
      << r.err;
  std::ofstream(dir / "self.in") << "log self.log\ninclude self.log\n";
  r = run_polydem({"-in", "self.in", "-log", "none"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("self.in:2: include: include file 'self.log' is the log file"),
            std::string::npos)
      << r.err;
  std::ofstream(dir / "table.in") << "thermo_modify table t.txt\njump t.txt\n";
  r = run_polydem({"-in", "table.in", "-log", "none"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("table.in:2: jump: jump file 't.txt' is the thermo table"),
            std::string::npos)
      << r.err;
  std::ofstream(dir / "screen.in") << "include out.txt\n";
  r = run_polydem({"-in", "screen.in", "-log", "none", "-screen", "out.txt"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("include file 'out.txt' is the screen file"), std::string::npos) << r.err;
  std::ofstream(dir / "log_on_screen.in") << "log out.txt\n";
  r = run_polydem({"-in", "log_on_screen.in", "-log", "none", "-screen", "out.txt"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("the log file 'out.txt' is the screen file, which polydem is writing "
                       "already"),
            std::string::npos)
      << r.err;
}

TEST(FullDisk, WriteRestartFailsCleanlyAndKeepsTheOldFile) {
  ScratchDirectory dir;
  std::ofstream(dir / "in.first") << kRestartSample << "write_restart state.h5\n";
  ASSERT_EQ(run_polydem({"-in", "in.first", "-log", "none"}, dir).exit_code, 0);
  const std::string old_file = read_text(dir / "state.h5");
  ASSERT_GT(old_file.size(), 2 * kLimit);

  std::ofstream(dir / "in.second")
      << kRestartSample << "run 10\nwrite_restart state.h5\nprint never\n";
  const ProcessResult result =
      run_polydem_with_file_limit({"-in", "in.second", "-log", "none"}, dir, kLimit);
  expect_clean_failure(result,
                       R"(in\.second:7: write_restart: cannot write restart file 'state\.h5': )"
                       R"(File too large \(the old 'state\.h5' is kept\))");
  EXPECT_EQ(result.out.find("never"), std::string::npos);
  EXPECT_EQ(read_text(dir / "state.h5"), old_file) << "the old restart is intact";
  expect_no_temporaries(dir);
}

TEST(FullDisk, CheckpointFailsCleanlyAndKeepsThePreviousCheckpoint) {
  ScratchDirectory dir;
  std::ofstream(dir / "in.first") << kRestartSample << "restart 5 ckpt.h5\nrun 5\n";
  ASSERT_EQ(run_polydem({"-in", "in.first", "-log", "none"}, dir).exit_code, 0);
  const std::string previous = read_text(dir / "ckpt.h5");
  ASSERT_GT(previous.size(), 2 * kLimit);

  std::ofstream(dir / "in.second") << kRestartSample << "restart 5 ckpt.h5\nrun 20\n";
  const ProcessResult result =
      run_polydem_with_file_limit({"-in", "in.second", "-log", "none"}, dir, kLimit);
  expect_clean_failure(result,
                       R"(in\.second:7: run: cannot write restart file 'ckpt\.h5': File too )"
                       R"(large \(the old 'ckpt\.h5' is kept\))");
  EXPECT_EQ(read_text(dir / "ckpt.h5"), previous);
  expect_no_temporaries(dir);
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

TEST(FullDisk, WriteDumpStopsWithItsNameAndLeavesNoTruncatedFile) {
  ScratchDirectory dir;
  std::ofstream(dir / "in.write_dump") << kSample << "run 10\nwrite_dump particles out/w.vtp\n";
  const auto r = run_polydem_with_file_limit(
      {"-in", "in.write_dump", "-log", "none", "-screen", "none"}, dir, 9000);
  expect_error_exit(r, "cannot write VTK file 'out/w.vtp': File too large\n");
  EXPECT_FALSE(fs::exists(dir / "out/w.vtp"));
  expect_no_temporaries(dir);
}

// Writers on a full disk: the executable runs with a file-size limit (RLIMIT_FSIZE, which holds
// for root too, with SIGXFSZ ignored so that a write beyond it fails with EFBIG, as on a full
// disk). Every writer must stop the run with an error naming its file and exit 1 -- never a
// crash, never exit 0 with a silently truncated file -- and leave no temporary file behind.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_polydem.hpp"

namespace {

namespace fs = std::filesystem;
using polydem_test::ProcessResult;
using polydem_test::read_text;

// run_polydem with every file the process writes limited to `limit` bytes.
ProcessResult run_with_file_limit(const std::vector<std::string>& args, const fs::path& dir,
                                  rlim_t limit) {
  const fs::path out = dir / ".stdout", err = dir / ".stderr";
  std::vector<std::string> words = {POLYDEM_EXECUTABLE};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {  // the child: only async-signal-safe calls until exec
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out_fd < 0 || err_fd < 0) ::_exit(126);
    ::dup2(out_fd, 1);
    ::dup2(err_fd, 2);
    const struct rlimit size_limit = {limit, limit};
    if (::setrlimit(RLIMIT_FSIZE, &size_limit) != 0) ::_exit(125);
    ::signal(SIGXFSZ, SIG_IGN);  // kept across exec: writes fail with EFBIG instead
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ProcessResult result;
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) != pid) {
    ADD_FAILURE() << "could not run " << POLYDEM_EXECUTABLE;
    return result;
  }
  result.signaled = WIFSIGNALED(status);
  result.signal = result.signaled ? WTERMSIG(status) : 0;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_text(out);
  result.err = read_text(err);
  return result;
}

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
    EXPECT_NE(entry.path().extension(), ".tmp") << "temporary left: " << entry.path();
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

}  // namespace

TEST(FullDisk, ThermoTableStopsTheRunWithItsNameAndKeepsOnlyCompleteRows) {
  polydem_test::ScratchDirectory dir;
  std::ofstream(dir / "in.table") << kSample
                                  << "thermo 10\nthermo_style custom step time ke ncontacts "
                                     "cn ufr wxx wyy\nthermo_modify table out/t.txt\nrun 20000\n";
  const auto r =
      run_with_file_limit({"-in", "in.table", "-log", "none", "-screen", "none"}, dir, 16384);
  expect_error_exit(r, "cannot write thermo table 'out/t.txt'");
  const auto rows = rows_of(dir / "out/t.txt");
  ASSERT_GT(rows.size(), 10u);
  for (const auto& row : rows) EXPECT_EQ(row.size(), rows.front().size()) << "a cut row";
  EXPECT_LE(fs::file_size(dir / "out/t.txt"), 16384u);
}

TEST(FullDisk, LogStopsTheRunWithItsName) {
  polydem_test::ScratchDirectory dir;
  std::ofstream(dir / "in.log") << kSample
                                << "thermo 10\nthermo_style custom step time ke ncontacts\n"
                                   "run 20000\n";
  const auto r =
      run_with_file_limit({"-in", "in.log", "-log", "log.txt", "-screen", "none"}, dir, 16384);
  expect_error_exit(r, "cannot write log file 'log.txt'");
}

TEST(FullDisk, DumpStopsTheRunWithoutATruncatedSnapshotOrCollection) {
  polydem_test::ScratchDirectory dir;
  // A snapshot of one particle (about 6 kB) fits the limit; one of 40 particles does not.
  std::ofstream(dir / "in.dump") << "shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3\n"
                                    "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
                                    "create_particles single sq 0 0\n"
                                    "dump d particles 10 out/d\nrun 0\n"
                                    "create_particles random 40 shapes sq material m seed 5 "
                                    "region 0.01 0.03 0 0.02\nrun 10\n";
  const auto r =
      run_with_file_limit({"-in", "in.dump", "-log", "none", "-screen", "none"}, dir, 9000);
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
  polydem_test::ScratchDirectory dir;
  // The walls snapshots are small (about 4.4 kB); the .pvd grows by one line per snapshot
  // until it no longer fits.
  std::ofstream(dir / "in.pvd") << kSample << "dump w walls 1 out/w\nrun 200\n";
  const auto r =
      run_with_file_limit({"-in", "in.pvd", "-log", "none", "-screen", "none"}, dir, 6000);
  expect_error_exit(r, "cannot write ParaView collection 'out/w.pvd'");
  const std::string pvd = read_text(dir / "out/w.pvd");
  EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos) << "the collection is complete";
  expect_no_temporaries(dir);
}

TEST(CollidingFiles, LogFileThatIsTheInputDeckIsRefusedAndTheDeckKept) {
  polydem_test::ScratchDirectory dir;
  const std::string deck = "print hello\n";
  std::ofstream(dir / "d.in") << deck;
  for (const std::string& log : {"d.in", "./d.in"}) {
    const auto r = polydem_test::run_polydem({"-in", "d.in", "-log", log}, dir);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("ERROR: the log file '" + log + "' is the input deck (d.in)"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(read_text(dir / "d.in"), deck);
  }
}

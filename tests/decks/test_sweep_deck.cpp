// examples/sweep/in.sweep, a uloop over four members that skips members whose result exists:
// run by one process (the single-partition case: members 1 to 4 in order) and, when MPI is
// built in, by `mpirun -np 2 polydem -partition 2x1` (each member run by exactly one partition,
// the log and screen of each partition written, an interrupted sweep finished by the same
// command).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <map>
#include <regex>

#include "run_polydem.hpp"

using polydem_test::copy_from_source;
using polydem_test::lines_of;
using polydem_test::ProcessResult;
using polydem_test::read_text;
using polydem_test::run_polydem;
#if POLYDEM_HAVE_MPI
using polydem_test::run_mpirun;
#endif
using polydem_test::ScratchDirectory;

namespace {

namespace fs = std::filesystem;

constexpr int kMembers = 4;

std::string member_file(int member) { return "member_" + std::to_string(member) + ".txt"; }

// Every member's file holds exactly one result line: it ran once (a second run appends).
void expect_each_member_ran_once(const fs::path& dir) {
  for (int member = 1; member <= kMembers; ++member) {
    std::vector<std::string> lines = lines_of(read_text(dir / member_file(member)));
    ASSERT_EQ(lines.size(), 1u) << member_file(member) << ":\n"
                                << read_text(dir / member_file(member));
    EXPECT_EQ(lines[0].rfind("member " + std::to_string(member) + ": step 10, px ", 0), 0u)
        << lines[0];
  }
}

// Members 2 and 3 finished before an interruption: their files exist.
void write_finished_members(const fs::path& dir) {
  for (int member : {2, 3}) std::ofstream(dir / member_file(member)) << "earlier run\n";
}

void expect_finished_members_untouched(const fs::path& dir) {
  for (int member : {2, 3}) EXPECT_EQ(read_text(dir / member_file(member)), "earlier run\n");
  for (int member : {1, 4}) {
    EXPECT_EQ(lines_of(read_text(dir / member_file(member))).size(), 1u) << member;
  }
}

#if POLYDEM_HAVE_MPI
// How often the universe log gives each value of the sweep to a partition.
std::map<int, int> handed_out_values(const std::string& universe_log) {
  std::map<int, int> count;
  std::regex handout(R"((Initial value|Increment via next: value) (\d+) of 4 on partition [01])");
  for (const std::string& line : lines_of(universe_log)) {
    std::smatch match;
    if (std::regex_search(line, match, handout)) ++count[std::stoi(match[2])];
  }
  return count;
}
#endif

}  // namespace

TEST(SweepDeck, OneProcessRunsEveryMemberInOrder) {
  ScratchDirectory dir;
  copy_from_source({"examples/sweep/in.sweep"}, dir);
  ProcessResult result = run_polydem({"-in", "in.sweep"}, dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  expect_each_member_ran_once(dir);
  std::vector<std::string> printed;
  for (const std::string& line : lines_of(result.out)) {
    if (line.rfind("member ", 0) == 0 || line == "sweep done") printed.push_back(line);
  }
  ASSERT_EQ(printed.size(), 5u) << result.out;
  for (int member = 1; member <= kMembers; ++member) {
    EXPECT_EQ(printed[member - 1].rfind("member " + std::to_string(member) + ":", 0), 0u);
  }
  EXPECT_EQ(printed.back(), "sweep done");
  EXPECT_FALSE(fs::exists(dir / "tmp.polydem.variable"));  // no handout with one partition
}

TEST(SweepDeck, OneProcessRunAgainFinishesOnlyTheMissingMembers) {
  ScratchDirectory dir;
  copy_from_source({"examples/sweep/in.sweep"}, dir);
  write_finished_members(dir);
  ProcessResult result = run_polydem({"-in", "in.sweep"}, dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  expect_finished_members_untouched(dir);
  EXPECT_NE(result.out.find("member 2: done already\nmember 3: done already\n"), std::string::npos)
      << result.out;
}

TEST(SweepDeck, ScreenToAFileAsInLammps) {
  ScratchDirectory dir;
  copy_from_source({"examples/sweep/in.sweep"}, dir);
  ProcessResult result = run_polydem({"-in", "in.sweep", "-screen", "screen.txt"}, dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "");
  EXPECT_NE(read_text(dir / "screen.txt").find("sweep done"), std::string::npos);
}

#if POLYDEM_HAVE_MPI

TEST(SweepDeck, TwoPartitionsUnderMpirunRunEachMemberExactlyOnce) {
  ScratchDirectory dir;
  copy_from_source({"examples/sweep/in.sweep"}, dir);
  ProcessResult result = run_mpirun(2, {"-partition", "2x1", "-in", "in.sweep"}, dir);
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  expect_each_member_ran_once(dir);
  for (const char* file : {"log.polydem", "log.polydem.0", "log.polydem.1", "screen.0", "screen.1"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  std::string universe_log = read_text(dir / "log.polydem");
  EXPECT_EQ(handed_out_values(universe_log), (std::map<int, int>{{1, 1}, {2, 1}, {3, 1}, {4, 1}}))
      << universe_log;
  EXPECT_NE(universe_log.find("Running on 2 partitions"), std::string::npos);
  EXPECT_NE(universe_log.find("Partition 0 finished"), std::string::npos) << universe_log;
  EXPECT_NE(universe_log.find("Partition 1 finished"), std::string::npos) << universe_log;
  // Each partition's own log and screen have its members; the terminal has the universe only.
  for (const char* file : {"log.polydem.0", "screen.1"}) {
    EXPECT_NE(read_text(dir / file).find("Partition "), std::string::npos) << file;
    EXPECT_NE(read_text(dir / file).find("sweep done"), std::string::npos) << file;
  }
  EXPECT_EQ(result.out.find("sweep done"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("Running on 2 partitions"), std::string::npos) << result.out;
}

// Also: -log names the universe log FILE and the partition logs FILE.K; -pscreen none.
TEST(SweepDeck, TwoPartitionsRunAgainFinishOnlyTheMissingMembers) {
  ScratchDirectory dir;
  copy_from_source({"examples/sweep/in.sweep"}, dir);
  write_finished_members(dir);
  ProcessResult result = run_mpirun(
      2, {"-partition", "2x1", "-in", "in.sweep", "-log", "sweep.log", "-pscreen", "none"}, dir);
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  expect_finished_members_untouched(dir);
  for (const char* file : {"sweep.log", "sweep.log.0", "sweep.log.1"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  for (const char* file : {"log.polydem", "log.polydem.0", "screen.0", "screen.1"})
    EXPECT_FALSE(fs::exists(dir / file)) << file;
  EXPECT_EQ(handed_out_values(read_text(dir / "sweep.log")).size(), 4u);
  std::string partition_logs = read_text(dir / "sweep.log.0") + read_text(dir / "sweep.log.1");
  EXPECT_NE(partition_logs.find("member 2: done already"), std::string::npos);
  EXPECT_NE(partition_logs.find("member 3: done already"), std::string::npos);
}

TEST(SweepDeck, AnErrorStopsOnlyItsPartitionAndTheOthersFinishTheSweep) {
  ScratchDirectory dir;
  std::string deck = read_text(fs::path(POLYDEM_SOURCE_DIR) / "examples/sweep/in.sweep");
  std::string run = "run          10\n";
  ASSERT_NE(deck.find(run), std::string::npos);
  deck.replace(deck.find(run), run.size(), run + "if \"${m} == 2\" then \"print $(1/0)\"\n");
  std::ofstream(dir / "in.failing") << deck;
  ProcessResult result = run_mpirun(2, {"-partition", "2x1", "-in", "in.failing"}, dir);
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("ERROR on partition 1: in.failing:"), std::string::npos) << result.err;
  for (int member : {1, 3, 4}) EXPECT_TRUE(fs::exists(dir / member_file(member))) << member;
  EXPECT_FALSE(fs::exists(dir / member_file(2)));
  std::string universe_log = read_text(dir / "log.polydem");
  EXPECT_NE(universe_log.find("Partition 1 stopped: ERROR: in.failing:"), std::string::npos)
      << universe_log;
  EXPECT_NE(universe_log.find("Partition 0 finished"), std::string::npos) << universe_log;
}

TEST(SweepDeck, PartitionsWithoutTheirProcessesAreAClearError) {
  ScratchDirectory dir;
  copy_from_source({"examples/sweep/in.sweep"}, dir);
  ProcessResult result = run_polydem({"-partition", "2x1", "-in", "in.sweep"}, dir);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("ERROR: -partition asks for 2 processes (2 partitions of one), but "
                            "the launcher started 1"),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(dir / member_file(1)));
}

#else

TEST(SweepDeck, PartitionSaysThatMpiIsNotBuiltIn) {
  ScratchDirectory dir;
  copy_from_source({"examples/sweep/in.sweep"}, dir);
  ProcessResult result = run_polydem({"-partition", "2x1", "-in", "in.sweep"}, dir);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("ERROR: -partition needs MPI, which is not built in"),
            std::string::npos)
      << result.err;
}

#endif

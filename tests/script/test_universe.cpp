// The partitions of a run as the deck sees them: -partition's words, the handout file's text,
// and the handout itself with partitions in threads taking the members of sweeps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "script/universe.hpp"
#include "util/error.hpp"

using polydem::script::parse_partition_sizes;
using polydem::script::take_from_handout;
using polydem::script::Universe;

namespace {

namespace fs = std::filesystem;

std::string partition_error(const std::vector<std::string>& words) {
  try {
    parse_partition_sizes(words);
  } catch (const polydem::Error& error) {
    return error.what();
  }
  return "no error";
}

class Handout : public ::testing::Test {
protected:
  Handout() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("polydem_handout_" + std::string(test->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~Handout() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string file() const { return (dir_ / "tmp.polydem.variable").string(); }

  // Partition `partition` of `partitions` of the run `run_id`, reporting into `lines`.
  Universe partition(int partitions, int partition, const std::string& run_id = "run-1") {
    return Universe(partitions, partition, file(), run_id, [this](const std::string& line) {
      std::lock_guard<std::mutex> guard(mutex_);
      lines_.push_back(line);
    });
  }
  std::vector<std::string> lines() const { return lines_; }

private:
  fs::path dir_;
  std::mutex mutex_;
  std::vector<std::string> lines_;
};

// What one partition does with a uloop of `count` members: its first, then `next` until none.
// The values of `variable m uloop COUNT`, as the sweep's definition gives them.
polydem::script::SweepValues uloop_values(long count) {
  return {count, polydem::script::sweep_key({"uloop", std::to_string(count)}),
          "uloop variable 'm'"};
}

std::vector<long> members_taken(Universe& universe, long count) {
  std::vector<long> members;
  for (long index = universe.start_sweep(uloop_values(count)); index < count;) {
    members.push_back(index);
    index = universe.take_next([&](long taken) { return "take " + std::to_string(taken); });
  }
  return members;
}

}  // namespace

TEST(PartitionSizes, ReadMxNAndNAsLammpsDoes) {
  EXPECT_EQ(parse_partition_sizes({"2x1"}), (std::vector<int>{1, 1}));
  EXPECT_EQ(parse_partition_sizes({"3"}), (std::vector<int>{3}));
  EXPECT_EQ(parse_partition_sizes({"2x1", "1", "1x4"}), (std::vector<int>{1, 1, 1, 4}));
}

TEST(PartitionSizes, AnythingElseIsAClearError) {
  for (const char* word : {"0x1", "2x0", "x1", "2x", "2x1x1", "-1", "two", "2*1", ""}) {
    EXPECT_NE(partition_error({word}).find("-partition expects MxN"), std::string::npos) << word;
  }
  EXPECT_EQ(partition_error({}), "-partition needs MxN (M partitions of N processes) or N");
}

TEST(HandoutText, ANewRunStartsAfterTheValuesThePartitionsBeganWith) {
  auto first = take_from_handout("", "run-1", 1, 2);
  EXPECT_EQ(first.index, 2);  // values 0 and 1 went to partitions 0 and 1 at the start
  auto second = take_from_handout(first.text, "run-1", 1, 2);
  EXPECT_EQ(second.index, 3);
  auto other_sweep = take_from_handout(second.text, "run-1", 2, 2);
  EXPECT_EQ(other_sweep.index, 2);
  EXPECT_EQ(take_from_handout(other_sweep.text, "run-1", 1, 2).index, 4);
  EXPECT_NE(other_sweep.text.find("\nrun run-1 sweep 1 next 4\nrun run-1 sweep 2 next 3\n"),
            std::string::npos)
      << other_sweep.text;
}

// Two runs in one directory at once (two mpirun of different decks, as a study split by hand):
// each keeps its own counters, neither restarts the other's sweep.
TEST(HandoutText, TwoRunsInOneDirectoryKeepTheirOwnCounters) {
  std::string text;
  auto take = [&](const std::string& run) {
    polydem::script::HandoutStep step = take_from_handout(text, run, 1, 2);
    text = step.text;
    return step.index;
  };
  EXPECT_EQ(take("run-a"), 2);
  EXPECT_EQ(take("run-b"), 2);
  EXPECT_EQ(take("run-a"), 3);
  EXPECT_EQ(take("run-b"), 3);
  EXPECT_EQ(take("run-b"), 4);
  EXPECT_EQ(take("run-a"), 4);
  // A file of the older form (a run line, then its sweeps) is read as that run's.
  text = text.substr(0, text.find('\n') + 1) + "run run-c\nsweep 1 next 7\nsweep 2 next 3\n";
  EXPECT_EQ(take("run-c"), 7);
  EXPECT_NE(text.find("run run-c sweep 2 next 3"), std::string::npos) << text;
  // Only the newest runs are kept.
  for (int k = 0; k < 40; ++k) take("run-" + std::to_string(k));
  EXPECT_EQ(text.find("run run-c "), std::string::npos);
  EXPECT_NE(text.find("run run-39 "), std::string::npos);
  EXPECT_NE(text.find("run run-8 "), std::string::npos);  // 32 runs: 8 .. 39
  EXPECT_EQ(text.find("run run-7 "), std::string::npos);
}

TEST(HandoutText, AFileLeftByAnotherRunIsIgnored) {
  auto old_run = take_from_handout(take_from_handout("", "run-1", 1, 2).text, "run-1", 1, 2);
  EXPECT_EQ(take_from_handout(old_run.text, "run-2", 1, 2).index, 2);
}

// A file of the handout's name that polydem did not write is somebody's text: it is refused,
// never replaced by the handout.
TEST(HandoutText, AFileThatIsNotAHandoutIsRefusedNotOverwritten) {
  try {
    take_from_handout("my notes\nrun 3 of the experiment\n", "run-2", 1, 2);
    ADD_FAILURE() << "no error";
  } catch (const polydem::Error& error) {
    EXPECT_NE(std::string(error.what()).find("is not a polydem handout file"), std::string::npos)
        << error.what();
  }
}

namespace {

void expect_damaged(const std::string& text, const std::string& line) {
  try {
    take_from_handout(text, "run-1", 1, 2);
    ADD_FAILURE() << "no error for " << text;
  } catch (const polydem::Error& error) {
    EXPECT_NE(std::string(error.what()).find("is damaged (line '" + line + "')"), std::string::npos)
        << error.what();
  }
}

}  // namespace

TEST(HandoutText, ADamagedFileIsAnError) {
  expect_damaged(take_from_handout("", "run-1", 1, 2).text + "run run-1 sweep 2 nxt 7\n",
                 "run run-1 sweep 2 nxt 7");
  expect_damaged(take_from_handout("", "run-1", 1, 2).text + "run run-2 sweep two next 7\n",
                 "run run-2 sweep two next 7");
  expect_damaged(take_from_handout("", "run-1", 1, 2).text + "sweep 2 nxt 7\n", "sweep 2 nxt 7");
}

TEST(OnePartition, ASweepCountsThroughEveryValueWithoutAFile) {
  Universe universe;
  EXPECT_FALSE(universe.partitioned());
  EXPECT_EQ(universe.partitions(), 1);
  EXPECT_EQ(members_taken(universe, 4), (std::vector<long>{0, 1, 2, 3}));
  EXPECT_EQ(members_taken(universe, 2), (std::vector<long>{0, 1}));  // a second sweep
  EXPECT_FALSE(fs::exists("tmp.polydem.variable"));
}

TEST_F(Handout, TwoPartitionsInThreadsTakeEachMemberExactlyOnce) {
  constexpr long kMembers = 40;
  Universe first = partition(2, 0), second = partition(2, 1);
  std::vector<long> taken_first, taken_second;
  std::thread other([&] { taken_second = members_taken(second, kMembers); });
  taken_first = members_taken(first, kMembers);
  other.join();
  EXPECT_EQ(taken_first.front(), 0);
  EXPECT_EQ(taken_second.front(), 1);
  std::vector<long> all = taken_first;
  all.insert(all.end(), taken_second.begin(), taken_second.end());
  std::sort(all.begin(), all.end());
  std::vector<long> expected(kMembers);
  for (long member = 0; member < kMembers; ++member) expected[member] = member;
  EXPECT_EQ(all, expected);
  // Every take was reported once, the two last ones past the end.
  EXPECT_EQ(lines().size(), static_cast<std::size_t>(kMembers - 2 + 2));
}

TEST_F(Handout, EachSweepHasItsOwnValuesAndAnOldRunsFileDoesNotCount) {
  {
    Universe old_run = partition(2, 0, "run-0");
    old_run.start_sweep(uloop_values(3));
    old_run.take_next([](long) { return ""; });
    old_run.take_next([](long) { return ""; });  // the file says value 4 is next
  }
  Universe first = partition(2, 0), second = partition(2, 1);
  EXPECT_EQ(members_taken(first, 3), (std::vector<long>{0, 2}));  // 3 is past the end
  EXPECT_EQ(members_taken(second, 3), (std::vector<long>{1}));
  // The second sweep starts afresh in both partitions.
  EXPECT_EQ(second.start_sweep(uloop_values(4)), 1);
  EXPECT_EQ(second.take_next([](long) { return ""; }), 2);
  EXPECT_EQ(first.start_sweep(uloop_values(4)), 0);
  EXPECT_EQ(first.take_next([](long) { return ""; }), 3);
}

// `variable m uloop 4` in one partition and `uloop 6` in another (through a -var or an if)
// would lose members 5 and 6: the partition that defines the sweep second is refused, naming
// both partitions and their counts; the same count of other values is refused too.
TEST_F(Handout, ASweepDefinedWithOtherValuesInAnotherPartitionIsRefused) {
  Universe first = partition(2, 0), second = partition(2, 1);
  EXPECT_EQ(first.start_sweep(uloop_values(4)), 0);
  try {
    second.start_sweep(uloop_values(6));
    ADD_FAILURE() << "no error";
  } catch (const polydem::Error& error) {
    EXPECT_NE(std::string(error.what())
                  .find("uloop variable 'm' has 6 values on partition 1, but partition 0 "
                        "defined the same sweep (the deck's sweep 1) with 4 values"),
              std::string::npos)
        << error.what();
  }
  const polydem::script::SweepValues words{4, polydem::script::sweep_key({"a", "b", "c", "d"}),
                                           "universe variable 'w'"};
  const polydem::script::SweepValues other{4, polydem::script::sweep_key({"a", "b", "c", "e"}),
                                           "universe variable 'w'"};
  EXPECT_EQ(first.start_sweep(words), 0);  // the second sweep
  Universe third = partition(2, 1);
  third.start_sweep(uloop_values(4));  // its first sweep matches
  try {
    third.start_sweep(other);
    ADD_FAILURE() << "no error";
  } catch (const polydem::Error& error) {
    EXPECT_NE(std::string(error.what()).find("with other values"), std::string::npos)
        << error.what();
  }
  Universe fourth = partition(2, 1);
  fourth.start_sweep(uloop_values(4));
  EXPECT_EQ(fourth.start_sweep(words), 1);  // the same values: accepted
}

TEST_F(Handout, ReportsGoToTheReporterInOrder) {
  Universe universe = partition(2, 1);
  universe.start_sweep(uloop_values(4));
  universe.report("starting");
  universe.take_next([](long taken) { return "took " + std::to_string(taken); });
  EXPECT_EQ(lines(), (std::vector<std::string>{"starting", "took 2"}));
}

TEST_F(Handout, ANonexistentPartitionIsAnError) {
  EXPECT_THROW(partition(2, 2), polydem::Error);
  EXPECT_THROW(partition(0, 0), polydem::Error);
}

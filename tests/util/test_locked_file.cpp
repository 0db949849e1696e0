// The locked file: a counter in it, taken by several threads and processes at once, gives each
// value to exactly one taker (what the sweep handout of -partition relies on).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "util/error.hpp"
#include "util/locked_file.hpp"

namespace {

namespace fs = std::filesystem;

class LockedFile : public ::testing::Test {
protected:
  LockedFile() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("polydem_locked_" + std::string(test->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~LockedFile() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

private:
  fs::path dir_;
};

// Takes the counter's value and leaves value + 1: the smallest possible handout.
long take(const std::string& path) {
  long taken = 0;
  polydem::update_locked_file(path, [&](const std::string& text) {
    taken = text.empty() ? 0 : std::stol(text);
    return std::to_string(taken + 1) + "\n";
  });
  return taken;
}

// Each of 0 .. count-1 exactly once.
void expect_each_value_once(std::vector<long> values, long count) {
  std::sort(values.begin(), values.end());
  ASSERT_EQ(values.size(), static_cast<std::size_t>(count));
  for (long value = 0; value < count; ++value) EXPECT_EQ(values[value], value);
}

}  // namespace

TEST_F(LockedFile, AnUpdateSeesTheTextOfTheLastOne) {
  std::string file = path("counter");
  EXPECT_EQ(take(file), 0);  // created empty
  EXPECT_EQ(take(file), 1);
  EXPECT_EQ(take(file), 2);
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "3\n");
}

TEST_F(LockedFile, AShorterTextReplacesTheWholeOldOne) {
  std::string file = path("text");
  polydem::update_locked_file(file, [](const std::string&) { return "a long first text\n"; });
  polydem::update_locked_file(file, [](const std::string&) { return "short\n"; });
  std::string seen;
  polydem::update_locked_file(file, [&](const std::string& text) {
    seen = text;
    return text;
  });
  EXPECT_EQ(seen, "short\n");
}

TEST_F(LockedFile, ThreadsTakingValuesGetEachValueExactlyOnce) {
  std::string file = path("counter");
  constexpr int kThreads = 4, kTakes = 100;
  std::vector<std::vector<long>> taken(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < kTakes; ++i) taken[t].push_back(take(file));
    });
  }
  for (std::thread& thread : threads) thread.join();
  std::vector<long> all;
  for (const auto& values : taken) all.insert(all.end(), values.begin(), values.end());
  expect_each_value_once(all, kThreads * kTakes);
}

TEST_F(LockedFile, ProcessesTakingValuesGetEachValueExactlyOnce) {
  std::string file = path("counter");
  constexpr int kProcesses = 3, kTakes = 100;
  std::vector<pid_t> children;
  for (int p = 0; p < kProcesses; ++p) {
    pid_t pid = ::fork();
    if (pid == 0) {  // the child writes what it took to its own file
      std::ofstream out(path("taken_" + std::to_string(p)));
      try {
        for (int i = 0; i < kTakes; ++i) out << take(file) << '\n';
      } catch (...) {
        ::_exit(2);
      }
      out.close();
      ::_exit(out ? 0 : 3);
    }
    ASSERT_GT(pid, 0);
    children.push_back(pid);
  }
  for (pid_t pid : children) {
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  std::vector<long> all;
  for (int p = 0; p < kProcesses; ++p) {
    std::ifstream in(path("taken_" + std::to_string(p)));
    for (long value; in >> value;) all.push_back(value);
  }
  expect_each_value_once(all, kProcesses * kTakes);
}

TEST_F(LockedFile, AnUpdateThatThrowsLeavesTheFileAsItWas) {
  std::string file = path("counter");
  take(file);
  EXPECT_THROW(polydem::update_locked_file(
                   file, [](const std::string&) -> std::string { throw polydem::Error("no"); }),
               polydem::Error);
  EXPECT_EQ(take(file), 1);
}

TEST_F(LockedFile, AFileThatCannotBeOpenedIsAnErrorNamingIt) {
  std::string file = path("missing_folder/counter");
  try {
    take(file);
    ADD_FAILURE() << "no error";
  } catch (const polydem::Error& error) {
    EXPECT_NE(std::string(error.what()).find("cannot open '" + file + "'"), std::string::npos)
        << error.what();
  }
}

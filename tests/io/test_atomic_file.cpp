// The temporaries of atomic writes (io/atomic_file.hpp): each is a new file of a name no one
// else uses, so a link planted under any name is never written through, two writers of one
// target never share a temporary (each rename puts one writer's complete content in place), and
// a failed write removes its temporary and keeps the old file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "io/atomic_file.hpp"
#include "util/error.hpp"

namespace fs = std::filesystem;

namespace {

class AtomicFileTest : public ::testing::Test {
protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("polydem_atomic_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::string path(const std::string& name) const { return (folder_ / name).string(); }
  std::vector<std::string> names() const {
    std::vector<std::string> all;
    for (const auto& entry : fs::directory_iterator(folder_))
      all.push_back(entry.path().filename().string());
    return all;
  }
  fs::path folder_;
};

std::string read_text(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace

TEST_F(AtomicFileTest, TheTemporaryIsANewFileNextToTheTargetNeverAnExistingName) {
  std::ofstream(path("victim")) << "keep";
  fs::create_symlink("victim", path("out.h5.tmp"));  // the name of earlier versions
  polydem::TemporaryFile file(path("out.h5"), "restart file");
  EXPECT_EQ(fs::path(file.path()).parent_path(), folder_);
  EXPECT_EQ(file.path().rfind(path("out.h5.tmp.") + std::to_string(::getpid()) + ".", 0), 0u)
      << file.path();
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(file.path())));
  file.write("new");
  file.commit();
  EXPECT_EQ(read_text(path("out.h5")), "new");
  EXPECT_EQ(read_text(path("victim")), "keep");
  EXPECT_TRUE(fs::is_symlink(path("out.h5.tmp")));
}

TEST_F(AtomicFileTest, TwoWritersOfOneTargetDoNotShareATemporaryAndTheLastRenameWins) {
  polydem::TemporaryFile first(path("state.h5"), "restart file");
  polydem::TemporaryFile second(path("state.h5"), "restart file");
  EXPECT_NE(first.path(), second.path());
  first.write("first writer's complete file");
  second.write("second writer's complete file");
  second.commit();
  first.commit();
  EXPECT_EQ(read_text(path("state.h5")), "first writer's complete file");
  EXPECT_EQ(names(), std::vector<std::string>{"state.h5"});
}

TEST_F(AtomicFileTest, ConcurrentWritersAlwaysLeaveOneWritersWholeContent) {
  // Four threads rewrite one file 100 times each with contents of different lengths; a reader
  // meanwhile sees only whole contents, and no write fails.
  const std::string target = path("shared.pvd");
  const auto content = [](int writer) { return std::string(1000 * (writer + 1), 'a' + writer); };
  polydem::write_file_atomically(target, content(0).data(), content(0).size(), "file");
  std::vector<std::thread> writers;
  std::vector<int> failures(4, 0);
  for (int w = 0; w < 4; ++w)
    writers.emplace_back([&, w] {
      const std::string text = content(w);
      for (int k = 0; k < 100; ++k) {
        try {
          polydem::write_file_atomically(target, text.data(), text.size(), "file");
        } catch (const polydem::Error&) {
          ++failures[w];
        }
      }
    });
  int torn = 0;
  for (int k = 0; k < 200; ++k) {
    const std::string seen = read_text(target);
    bool whole = false;
    for (int w = 0; w < 4; ++w) whole = whole || seen == content(w);
    if (!whole) ++torn;
  }
  for (auto& writer : writers) writer.join();
  EXPECT_EQ(failures, std::vector<int>(4, 0));
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(names(), std::vector<std::string>{"shared.pvd"});
}

TEST_F(AtomicFileTest, AFailedCreationNamesTheTargetAndLeavesTheOldFile) {
  // A target whose temporary name is too long for the file system (NAME_MAX 255): the creation
  // fails, whoever runs the test (permissions do not stop root).
  const std::string name = std::string(250, 'x');
  std::ofstream(path(name)) << "old";
  try {
    polydem::write_file_atomically(path(name), "new", 3, "restart file");
    FAIL() << "expected an error";
  } catch (const polydem::Error& error) {
    // The path is cut in the message (util/error.hpp) but keeps its start and its file name.
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("cannot create restart file '" + folder_.string(), 0), 0u) << message;
    EXPECT_NE(message.find("xxx' (" + std::to_string(path(name).size()) + " characters)"),
              std::string::npos)
        << message;
  }
  EXPECT_EQ(read_text(path(name)), "old");
  EXPECT_EQ(names(), std::vector<std::string>{name});
}

TEST_F(AtomicFileTest, AnUncommittedTemporaryIsRemoved) {
  std::string temporary;
  {
    polydem::TemporaryFile file(path("never.vtp"), "VTK file");
    file.write("half");
    temporary = file.path();
    EXPECT_TRUE(fs::exists(temporary));
  }
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_TRUE(names().empty());
}

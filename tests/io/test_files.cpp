// same_file: two spellings of one path are the same file, whether it exists yet or not; the
// guards that keep outputs off the decks and off each other (two dumps of one FILE, a log that
// is the deck) rely on it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/files.hpp"

namespace fs = std::filesystem;

namespace {

// A scratch folder as the working directory for the test's lifetime.
class InScratchFolder : public ::testing::Test {
protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("polydem_files_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    previous_ = fs::current_path();
    fs::current_path(folder_);
  }
  void TearDown() override {
    fs::current_path(previous_);
    fs::remove_all(folder_);
  }
  fs::path folder_, previous_;
};

}  // namespace

TEST_F(InScratchFolder, SpellingsOfAPathInAFolderNotMadeYetAreOneFile) {
  EXPECT_TRUE(polydem::same_file("out/x", "./out//x"));
  EXPECT_TRUE(polydem::same_file("out/x", (folder_ / "out" / "x").string()));
  EXPECT_TRUE(polydem::same_file("out/x", "out/sub/../x"));
  EXPECT_FALSE(polydem::same_file("out/x", "out/y"));
  EXPECT_FALSE(polydem::same_file("out/x", "other/x"));
}

TEST_F(InScratchFolder, SpellingsOfAnExistingFileAndItsLinksAreOneFile) {
  fs::create_directories("out");
  std::ofstream("out/x") << "x";
  fs::create_symlink(folder_ / "out" / "x", "link");
  fs::create_hard_link("out/x", "hard");
  EXPECT_TRUE(polydem::same_file("out/x", "./out//x"));
  EXPECT_TRUE(polydem::same_file("out/x", "link"));
  EXPECT_TRUE(polydem::same_file("hard", "out/x"));
  EXPECT_FALSE(polydem::same_file("out/x", "out/y"));
}

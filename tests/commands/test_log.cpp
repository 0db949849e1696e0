// The log command: switching, appending to and closing the log file.
#include <fstream>
#include <sstream>

#include "fixture.hpp"

namespace {

std::string read(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace

TEST_F(DeckTest, LogSwitchesTheLogFile) {
  std::string first = write_file("first.log", "");
  std::string second = write_file("second.log", "");
  run("echo none\nlog " + first + "\nprint one\nlog " + second + "\nprint two\n");
  log().flush();
  EXPECT_EQ(read(first), "one\n");
  EXPECT_EQ(read(second), "two\n");
}

TEST_F(DeckTest, LogAppendKeepsTheOldContent) {
  std::string path = write_file("append.log", "earlier\n");
  run("echo none\nlog " + path + " append\nprint later\n");
  log().flush();
  EXPECT_EQ(read(path), "earlier\nlater\n");
}

TEST_F(DeckTest, LogNoneClosesTheLogFile) {
  std::string path = write_file("closed.log", "");
  run("echo none\nlog " + path + "\nlog none\nprint only_screen\n");
  EXPECT_FALSE(log().has_file());
  EXPECT_EQ(read(path), "");
  EXPECT_EQ(output(), "only_screen\n");
}

TEST_F(DeckTest, LogRejectsBadArguments) {
  expect_error("log\n", R"(test\.in:1: log: expected 1 argument)");
  expect_error("log x.log sometimes\n", R"(test\.in:1: log: unknown keyword 'sometimes')");
  expect_error("log none extra\n", R"(unexpected argument 'extra')");
  // A folder that cannot be made (its parent is a file).
  const std::string plain = write_file("plain", "");
  expect_error("log " + plain + "/x.log\n", "log: cannot open log file '.*plain/x\\.log'");
}

TEST_F(DeckTest, LogRefusesTheDeckBeingReadAndTheThermoTable) {
  const std::string deck = write_file("d.in", "");
  const std::string text = "print before\nlog " + deck + "\nprint after\n";
  std::ofstream(deck) << text;
  try {
    interpreter().run_file(deck);
    ADD_FAILURE() << "expected an error";
  } catch (const polydem::Error& e) {
    EXPECT_NE(
        std::string(e.what()).find(":2: log: the log file '" + deck + "' is the deck being read"),
        std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read(deck), text) << "the deck is intact";
  // An included deck is being read too.
  const std::string included = write_file("inc.in", "");
  std::ofstream(included) << "log " << included << "\n";
  expect_error("include " + included + "\n", "is the deck being read");
  const std::string table = write_file("t.txt", "");
  expect_error("thermo_modify table " + table + "\nlog " + table + "\n",
               "the log file '.*t\\.txt' is the thermo table");
}

TEST_F(DeckTest, LogAndPrintCreateAMissingFolderAsEveryWriterDoes) {
  const std::string base = write_file("placeholder", "");
  const std::string folder = base + ".d/out";
  run("log " + folder + "/run.log\nprint one file " + folder + "/a.txt\nprint two append " +
      folder + "/b/c.txt\nprint three\nlog none\n");
  EXPECT_EQ(read(folder + "/a.txt"), "one\n");
  EXPECT_EQ(read(folder + "/b/c.txt"), "two\n");
  EXPECT_NE(read(folder + "/run.log").find("three"), std::string::npos);
  std::error_code ignored;
  std::filesystem::remove_all(base + ".d", ignored);
}

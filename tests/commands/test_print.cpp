// The print command: substitution at run time, quotes, and its screen/file/append keywords.
#include <fstream>
#include <sstream>

#include "fixture.hpp"
#include "script/language_commands.hpp"

namespace {

std::string read(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace

TEST_F(DeckTest, PrintSubstitutesInsideItsQuotesWhenItRuns) {
  run("variable a equal 2.5\nprint \"a = ${a}, twice $(2*v_a)\"\n");
  EXPECT_EQ(output(), "a = 2.5, twice 5\n");
}

TEST_F(DeckTest, PrintFormatsImmediateValuesLikeLammps) {
  run("variable x equal 10.25\nprint \"$(0.5*1) $(v_x) $(1/3) $(2e5) $(-0.0)\"\n");
  EXPECT_EQ(output(), "0.5 10.25 0.333333333333333 200000 0\n");
}

TEST_F(DeckTest, PrintTakesEveryKindOfQuote) {
  run("print 'single \"double\" inside'\nprint \"\"\"triple with \"inner\" quotes\"\"\"\n"
      "print unquoted\n");
  EXPECT_EQ(output(), "single \"double\" inside\ntriple with \"inner\" quotes\nunquoted\n");
}

TEST_F(DeckTest, PrintScreenNoWritesOnlyToTheLogFile) {
  std::string log_path = write_file("print.log", "");
  log().open_file(log_path);
  interpreter().set_echo(polydem::script::Echo::none);
  run("print \"hidden\" screen no\nprint shown\n");
  log().close_file();
  EXPECT_EQ(output(), "shown\n");
  EXPECT_EQ(read(log_path), "hidden\nshown\n");
}

TEST_F(DeckTest, PrintFileReplacesAndAppendAppends) {
  std::string path = write_file("out.txt", "old content\n");
  run("print first file " + path + "\nprint second append " + path + " screen no\n");
  EXPECT_EQ(read(path), "first\nsecond\n");
  EXPECT_EQ(output(), "first\n");
}

TEST_F(DeckTest, PrintRefusesToWriteTheDeckBeingRead) {
  const std::string deck = write_file("d.in", "");
  std::ofstream(deck) << "print hello file " << deck << "\n";
  EXPECT_THROW(interpreter().run_file(deck), polydem::Error);
  std::ifstream in(deck);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "print hello file " + deck);
}

TEST_F(DeckTest, PrintRejectsBadKeywords) {
  expect_error("print hello world\n", R"(test\.in:1: print: unknown keyword 'world')");
  expect_error("print hi screen maybe\n", R"(expected yes or no for 'screen', got 'maybe')");
  expect_error("print hi file a append b\n", R"(give either 'file' or 'append', not both)");
  expect_error("print hi screen\n", R"(keyword 'screen' needs 1 value)");
  expect_error("print\n", R"(test\.in:1: print: expected 1 argument: print TEXT)");
}

TEST_F(DeckTest, PrintOfAnUndefinedVariableNamesIt) {
  expect_error("print \"x = ${nope}\"\n", R"(^test\.in:1: print: undefined variable 'nope'$)");
}

TEST(PrintCommand, FileAccessCanBeForbidden) {
  polydem::Log log;
  log.set_screen(false);
  polydem::Simulation sim(log);
  polydem::script::Registry registry;
  polydem::script::register_language_commands(registry);
  polydem::script::InterpreterOptions options;
  options.allow_file_access = false;
  polydem::script::Interpreter interpreter(registry, sim, log, options);
  try {
    interpreter.run_text("print x file should_not_exist.txt\n", "fuzz.in");
    FAIL() << "print file ran without file access";
  } catch (const polydem::Error& error) {
    EXPECT_STREQ(error.what(),
                 "fuzz.in:1: print: print to a file is disabled: this interpreter may not access "
                 "files");
  }
  EXPECT_FALSE(std::ifstream("should_not_exist.txt").good());
}

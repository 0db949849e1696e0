// The echo command: where each line is echoed before it runs.
#include <fstream>
#include <sstream>

#include "fixture.hpp"

TEST_F(DeckTest, EchoScreenShowsEachLineAsWrittenBeforeItRuns) {
  run("echo screen\nvariable a equal 1\nprint \"a=${a}\"   # comment\n");
  EXPECT_EQ(output(), "variable a equal 1\nprint \"a=${a}\"   # comment\na=1\n");
}

TEST_F(DeckTest, EchoShowsALineAgainAfterSubstitutionAsLammpsDoes) {
  run("echo screen\nvariable pc index 200e3\nprint ${pc}   # the pressure\nprint $(2*3)\n");
  EXPECT_EQ(output(),
            "variable pc index 200e3\n"
            "print ${pc}   # the pressure\nprint 200e3\n200e3\n"
            "print $(2*3)\nprint 6\n6\n");
}

TEST_F(DeckTest, EchoNoneAndLogKeepTheScreenQuiet) {
  run("echo none\nprint a\necho log\nprint b\n");
  EXPECT_EQ(output(), "a\nb\n");
}

TEST_F(DeckTest, EchoLogAndBothWriteToTheLogFile) {
  std::string path = write_file("echo.log", "");
  log().open_file(path);
  run("echo both\nprint x\necho log\nprint y\n");
  log().close_file();
  EXPECT_EQ(output(), "print x\nx\necho log\ny\n");
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  // "echo both" itself is echoed with the setting before it: log only.
  EXPECT_EQ(text.str(), "echo both\nprint x\nx\necho log\nprint y\ny\n");
}

TEST_F(DeckTest, EchoIncludesCommandsRunByIf) {
  run("echo screen\nif \"1\" then \"print hi\"\n");
  EXPECT_EQ(output(), "if \"1\" then \"print hi\"\nprint hi\nhi\n");
}

TEST_F(DeckTest, EchoRejectsOtherWords) {
  expect_error("echo loud\n",
               R"(test\.in:1: echo: expected none, screen, log or both, got 'loud')");
  expect_error("echo\n", R"(expected 1 argument)");
}

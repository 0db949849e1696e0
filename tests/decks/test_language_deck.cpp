// in.language (+ language_included.in), the contract of the deck language, run by the built
// executable: the printed lines must be exactly those its comments promise.
#include <gtest/gtest.h>

#include <regex>

#include "run_polydem.hpp"

using polydem_test::copy_from_source;
using polydem_test::lines_of;
using polydem_test::run_polydem;
using polydem_test::ScratchDirectory;

namespace {

// The expected screen of in.language, from the comments in the deck.
const std::vector<std::string> kLanguageLines = {
    "b = 10",
    "immediate: 10.25",
    "name is polydem",
    "pressure 200e3",  // the word as written, not 200000
    "pressure 400e3",
    "pressure 800e3",
    "pressure 1600e3",
    "after loop",
    "a is big",
    "i=1",
    "i=2",
    "i=3",
    "cell 1 1 at 0.5",
    "cell 1 2 at 1",
    "cell 2 1 at 0.5",
    "cell 2 2 at 1",
    "triple quoted with \"inner\" quotes",
    "a long line that is continued",
    "included file sees a = 2.5",
};

void expect_language_screen(const polydem_test::ProcessResult& result,
                            const std::vector<std::string>& expected) {
  EXPECT_FALSE(result.signaled) << "killed by signal " << result.signal;
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  std::vector<std::string> lines = lines_of(result.out);
  ASSERT_EQ(lines.size(), expected.size() + 2) << result.out;
  EXPECT_TRUE(std::regex_match(lines.front(), std::regex(R"(polydem \(version [0-9.]+\))")))
      << lines.front();
  EXPECT_TRUE(std::regex_match(lines.back(), std::regex(R"(Total wall time: \d+:\d\d:\d\d)")))
      << lines.back();
  std::vector<std::string> printed(lines.begin() + 1, lines.end() - 1);
  EXPECT_EQ(printed, expected);
}

}  // namespace

TEST(LanguageDeck, PrintsExactlyTheLinesItsCommentsPromise) {
  ScratchDirectory dir;
  copy_from_source({"tests/decks/data/in.language", "tests/decks/data/language_included.in"}, dir);
  expect_language_screen(run_polydem({"-in", "in.language"}, dir), kLanguageLines);
}

TEST(LanguageDeck, TheCopyInExamplesPrintsTheSame) {
  ScratchDirectory dir;
  copy_from_source({"examples/language/in.language", "examples/language/language_included.in"},
                   dir);
  expect_language_screen(run_polydem({"-in", "in.language"}, dir), kLanguageLines);
}

TEST(LanguageDeck, CommandLineVarWinsOverTheDecksIndexVariable) {
  ScratchDirectory dir;
  copy_from_source({"tests/decks/data/in.language", "tests/decks/data/language_included.in"}, dir);
  std::vector<std::string> expected = kLanguageLines;
  expected.erase(expected.begin() + 3, expected.begin() + 7);
  expected.insert(expected.begin() + 3, {"pressure -5", "pressure 7"});
  expect_language_screen(run_polydem({"-in", "in.language", "-var", "p", "-5", "7"}, dir),
                         expected);
}

TEST(LanguageDeck, DeckOnStandardInputRunsTheSame) {
  ScratchDirectory dir;
  copy_from_source({"tests/decks/data/in.language", "tests/decks/data/language_included.in"}, dir);
  std::string deck = polydem_test::read_text(dir / "in.language");
  expect_language_screen(run_polydem({}, dir, deck), kLanguageLines);
}

TEST(LanguageDeck, LogFileHoldsTheEchoedCommandsAndTheOutput) {
  ScratchDirectory dir;
  copy_from_source({"tests/decks/data/in.language", "tests/decks/data/language_included.in"}, dir);
  auto result = run_polydem({"-in", "in.language"}, dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  std::string log = polydem_test::read_text(dir / "log.polydem");
  EXPECT_NE(log.find("polydem (version "), std::string::npos);
  EXPECT_NE(log.find("print     \"b = ${b}\"                          # b = 10\nb = 10\n"),
            std::string::npos)
      << "the default -echo log writes each command before its output";
  EXPECT_NE(log.find("print \"included file sees a = ${a}\"\nincluded file sees a = 2.5\n"),
            std::string::npos);
  EXPECT_NE(log.find("Total wall time: "), std::string::npos);
}

TEST(LanguageDeck, EchoScreenShowsTheCommandsAndScreenNoneHidesEverything) {
  ScratchDirectory dir;
  copy_from_source({"tests/decks/data/in.language", "tests/decks/data/language_included.in"}, dir);
  auto echoed = run_polydem({"-in", "in.language", "-echo", "screen", "-log", "none"}, dir);
  EXPECT_EQ(echoed.exit_code, 0);
  EXPECT_NE(echoed.out.find("variable  a     equal 2.5\n"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "log.polydem"));

  auto quiet = run_polydem({"-in", "in.language", "-screen", "none", "-log", "quiet.log"}, dir);
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.out, "");
  EXPECT_NE(polydem_test::read_text(dir / "quiet.log").find("a is big\n"), std::string::npos);
}

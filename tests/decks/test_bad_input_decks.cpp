// What a user sees for a bad deck or command line: one line "ERROR: FILE:LINE: COMMAND: ..." on
// stderr, exit status 1, no traceback, no abort or core dump, and what ran before it printed.
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>
#include <regex>

#include "run_polydem.hpp"

using polydem_test::ProcessResult;
using polydem_test::run_polydem;
using polydem_test::ScratchDirectory;

namespace {

// A clean failure: exit status 1 (not a signal), and stderr exactly "ERROR: <message>\n".
void expect_clean_error(const ProcessResult& result, const std::string& message_regex) {
  EXPECT_FALSE(result.signaled) << "killed by signal " << result.signal;
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(std::regex_match(result.err, std::regex("ERROR: " + message_regex + "\n")))
      << "stderr: " << result.err << "\nexpected: ERROR: " << message_regex;
  for (const char* sign : {"terminate called", "Aborted", "core dumped", "Traceback", "#0 ",
                           "what():", "Segmentation"}) {
    EXPECT_EQ(result.err.find(sign), std::string::npos) << sign;
  }
}

ProcessResult run_deck(const std::string& deck) {
  ScratchDirectory dir;
  std::ofstream(dir / "in.bad") << deck;
  return run_polydem({"-in", "in.bad"}, dir);
}

}  // namespace

TEST(BadInputDecks, TypoInAKeywordStopsAtItsLineNamingTheCommandAndTheWord) {
  ScratchDirectory dir;
  polydem_test::copy_from_source({"tests/decks/data/in.bad_keyword"}, dir);
  ProcessResult result = run_polydem({"-in", "in.bad_keyword"}, dir);
  // The shared keyword parser names the command and the misspelt word.
  expect_clean_error(
      result,
      R"(in\.bad_keyword:6: shear: unknown keyword 'strian' )"
      R"(\(available: rate, strain, path, sigma3, vmax, inertial; did you mean 'strain'\?\))");
  EXPECT_NE(result.out.find("starting\n"), std::string::npos);
  EXPECT_EQ(result.out.find("never reached"), std::string::npos);
  EXPECT_NE(polydem_test::read_text(dir / "log.polydem").find("ERROR: in.bad_keyword:6: "),
            std::string::npos)
      << "the error is in the log file too";
}

TEST(BadInputDecks, UnbalancedQuotes) {
  expect_clean_error(run_deck("print ok\nprint \"no end\n"),
                     R"(in\.bad:2: print: unbalanced quotes: no closing " for the quote opened )"
                     R"(at column 7)");
}

TEST(BadInputDecks, UndefinedVariable) {
  expect_clean_error(run_deck("print \"x is ${nope}\"\n"),
                     R"(in\.bad:1: print: undefined variable 'nope')");
}

TEST(BadInputDecks, JumpToAMissingLabel) {
  expect_clean_error(run_deck("label start\njump SELF finish\n"),
                     R"(in\.bad:2: jump: label 'finish' not found in in\.bad)");
}

TEST(BadInputDecks, DivisionByZero) {
  expect_clean_error(run_deck("variable z equal 0\nvariable r equal 1/v_z\nprint \"${r}\"\n"),
                     R"(in\.bad:3: print: division by zero in expression '1/v_z')");
}

TEST(BadInputDecks, MissingIncludeFile) {
  expect_clean_error(run_deck("include nope.in\n"),
                     R"(in\.bad:1: include: cannot open include file 'nope\.in')");
}

TEST(BadInputDecks, ErrorInAnIncludedFileShowsTheChain) {
  ScratchDirectory dir;
  std::ofstream(dir / "in.main") << "print start\ninclude inner.in\n";
  std::ofstream(dir / "inner.in") << "\nprint \"${missing}\"\n";
  expect_clean_error(run_polydem({"-in", "in.main"}, dir),
                     R"(in\.main:2: include: inner\.in:2: print: undefined variable 'missing')");
}

TEST(BadInputDecks, UnknownCommand) {
  expect_clean_error(run_deck("prnt \"hi\"\n"),
                     R"(in\.bad:1: unknown command 'prnt' \(available: atom_modify, .*, )"
                     R"(write_restart; did you mean 'print'\?\))");
}

TEST(BadInputDecks, MissingDeckFile) {
  ScratchDirectory dir;
  expect_clean_error(run_polydem({"-in", "nope.in"}, dir), R"(cannot open deck file 'nope\.in')");
}

TEST(BadInputDecks, BadCommandLineFlags) {
  ScratchDirectory dir;
  expect_clean_error(
      run_polydem({"-frobnicate"}, dir),
      R"(unknown command-line argument '-frobnicate' \(polydem -h lists the flags\))");
  expect_clean_error(run_polydem({"-in"}, dir), R"(command-line flag -in needs a value)");
  expect_clean_error(run_polydem({"-echo", "loud"}, dir),
                     R"(-echo expects none, screen, log or both, got 'loud')");
}

TEST(BadInputDecks, QuitStatusBecomesTheExitStatus) {
  ProcessResult result = run_deck("print before\nquit 3\nprint after\n");
  EXPECT_FALSE(result.signaled);
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_EQ(result.err, "");
  EXPECT_NE(result.out.find("before\n"), std::string::npos);
  EXPECT_EQ(result.out.find("after"), std::string::npos);
  EXPECT_NE(result.out.find("Total wall time: "), std::string::npos);
}

TEST(Help, ListsEveryCommandWithItsSummary) {
  ScratchDirectory dir;
  ProcessResult result = run_polydem({"-h"}, dir);
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("Usage: polydem"), std::string::npos);
  for (const char* line : {"  variable           define a variable", "  print              print a",
                           "  if                 run commands when", "  quit               stop"}) {
    EXPECT_NE(result.out.find(line), std::string::npos) << line << "\n" << result.out;
  }
}

TEST(Help, ShowsACommandsManualPageFromAnyDirectory) {
  ScratchDirectory dir;
  ProcessResult result = run_polydem({"-h", "jump"}, dir);
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.out.rfind("# jump\n", 0), 0u) << result.out;
  EXPECT_NE(result.out.find("## Related commands"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "log.polydem")) << "help starts no run";
}

TEST(Help, UnknownCommandIsAnError) {
  ScratchDirectory dir;
  expect_clean_error(run_polydem({"-h", "shaer"}, dir),
                     R"(no manual page for 'shaer' \(polydem -h lists the commands\))");
}

TEST(BadInputDecks, UnknownContactChoiceStopsAtItsLine) {
  expect_clean_error(run_deck("units si\ncontact linear normal energy dashpot stiff\n"),
                     R"(in\.bad:2: contact: dashpot must be 'nominal' or 'contact', got 'stiff')");
}

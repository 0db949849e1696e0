// The interpreter: reading lines, dispatching, error locations, control flow and its limits.
// Only the language commands are registered here; tests/commands covers each command.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "script/interpreter.hpp"
#include "script/language_commands.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

using polydem::Error;
using polydem::script::InterpreterOptions;

namespace {

class InterpreterTest : public ::testing::Test {
protected:
  InterpreterTest() : sim_(log_) {
    log_.set_screen(false);
    log_.set_capture(&output_);
    polydem::script::register_language_commands(registry_);
  }

  polydem::script::Interpreter& interpreter(InterpreterOptions options = {}) {
    interpreter_ = std::make_unique<polydem::script::Interpreter>(registry_, sim_, log_, options);
    return *interpreter_;
  }

  std::string error_of(const std::string& deck, InterpreterOptions options = {}) {
    try {
      interpreter(options).run_text(deck, "in.main");
    } catch (const Error& error) {
      return error.what();
    }
    return "no error";
  }

  polydem::Log log_;
  std::string output_;
  polydem::Simulation sim_;
  polydem::script::Registry registry_;
  std::unique_ptr<polydem::script::Interpreter> interpreter_;
};

}  // namespace

TEST_F(InterpreterTest, ErrorsNameFileLineAndCommand) {
  EXPECT_EQ(error_of("print ok\n\n# comment\nprint \"${nope}\"\n"),
            "in.main:4: print: undefined variable 'nope'");
  EXPECT_EQ(error_of("xyz 1 2\n"),
            "in.main:1: unknown command 'xyz' (available: clear, echo, if, include, jump, label, "
            "log, next, print, quit, variable)");
}

TEST_F(InterpreterTest, UnknownCommandSuggestsTheClosestOne) {
  EXPECT_EQ(error_of("prnt hi\n"),
            "in.main:1: unknown command 'prnt' (available: clear, echo, if, include, jump, label, "
            "log, next, print, quit, variable; did you mean 'print'?)");
  EXPECT_NE(error_of("varible a equal 1\n").find("did you mean 'variable'?"), std::string::npos);
}

TEST_F(InterpreterTest, ContinuedLineIsReportedAtItsFirstLine) {
  EXPECT_EQ(error_of("print \"a &\n  b\"\nprint \"${nope}\"\n"),
            "in.main:3: print: undefined variable 'nope'");
  EXPECT_EQ(error_of("print \"${nope} &\n  more\"\n"),
            "in.main:1: print: undefined variable 'nope'");
}

TEST_F(InterpreterTest, LexicalErrorsStillNameTheCommand) {
  EXPECT_EQ(error_of("print \"abc\n"),
            "in.main:1: print: unbalanced quotes: no closing \" for the quote opened at column 7");
  EXPECT_EQ(error_of("print ${nope}\n"), "in.main:1: print: undefined variable 'nope'");
  EXPECT_EQ(error_of("${nope} x\n"), "in.main:1: undefined variable 'nope'");
}

TEST_F(InterpreterTest, CommandNameMayComeFromAVariable) {
  interpreter().run_text("variable cmd string print\n${cmd} hello\n", "in.main");
  EXPECT_EQ(output_, "hello\n");
  EXPECT_EQ(error_of("variable cmd string print\n${cmd} a b\n"),
            "in.main:2: print: unknown keyword 'b' (available: screen, file, append)");
  EXPECT_EQ(
      error_of("variable cmd string xyz\n${cmd}\n"),
      "in.main:2: unknown command 'xyz' (available: clear, echo, if, include, jump, label, log, "
      "next, print, quit, variable)");
}

TEST_F(InterpreterTest, QuotedTextIsSubstitutedOnlyWhenTheCommandAsks) {
  // The label word is not substituted by the line (it is quoted), so it is found as written.
  interpreter().run_text("jump SELF '${x}'\nprint no\nlabel ${x}\nprint yes\n", "in.main");
  EXPECT_EQ(output_, "yes\n");
}

TEST_F(InterpreterTest, MultiLineTripleQuotedText) {
  interpreter().run_text("print \"\"\"first\nsecond\"\"\"\nprint third\n", "in.main");
  EXPECT_EQ(output_, "first\nsecond\nthird\n");
}

TEST_F(InterpreterTest, LongLoopsRunWithoutACommandLimitByDefault) {
  interpreter().run_text("variable i loop 20000\nlabel a\nnext i\njump SELF a\nprint done\n",
                         "in.main");
  EXPECT_EQ(output_, "done\n");
  // variable, label, then next + jump per pass (a jump resumes after the label), then print.
  EXPECT_EQ(interpreter_->commands_executed(), 2 + 2 * 20000 + 1);
}

TEST_F(InterpreterTest, CommandLimitStopsAnEndlessLoop) {
  InterpreterOptions options;
  options.max_commands = 100;
  EXPECT_EQ(error_of("label a\njump SELF a\n", options),
            "in.main:2: more than 100 commands run: the command limit of this run was reached");
}

TEST_F(InterpreterTest, RunawayLineGrowthIsAnError) {
  InterpreterOptions options;
  options.max_line_length = 1000;
  std::string message =
      error_of("variable s string x\nlabel a\nvariable s string ${s}${s}\njump SELF a\n", options);
  EXPECT_EQ(message, "in.main:3: variable: line longer than 1000 characters after substitution");
}

TEST_F(InterpreterTest, CommandRunningItselfThroughIfStopsAtTheNestingLimit) {
  std::string message = error_of("variable s string 'if 1 then \"${s}\"'\n${s}\n");
  EXPECT_NE(message.find("nested more than 64 levels deep"), std::string::npos) << message;
  EXPECT_EQ(message.rfind("in.main:2: if: if: if: ", 0), 0u) << message;
}

TEST_F(InterpreterTest, FileAccessCanBeForbidden) {
  InterpreterOptions options;
  options.allow_file_access = false;
  EXPECT_EQ(error_of("include x.in\n", options),
            "in.main:1: include: include is disabled: this interpreter may not access files");
  EXPECT_EQ(error_of("log x.log\n", options),
            "in.main:1: log: log is disabled: this interpreter may not access files");
  EXPECT_EQ(error_of("jump x.in\n", options),
            "in.main:1: jump: jump to a file is disabled: this interpreter may not access files");
  EXPECT_EQ(error_of("log none\njump SELF end\nlabel end\n", options), "no error");
}

TEST_F(InterpreterTest, MissingDeckFileIsAnError) {
  try {
    interpreter().run_file("nope_no_such_deck.in");
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "cannot open deck file 'nope_no_such_deck.in'");
  }
  EXPECT_THROW(interpreter().run_file(std::filesystem::temp_directory_path().string()), Error);
}

TEST_F(InterpreterTest, RunFileReportsErrorsWithThePathAsGiven) {
  std::filesystem::path path = std::filesystem::temp_directory_path() /
                               ("polydem_run_file_" + std::to_string(::getpid()) + ".in");
  std::ofstream(path) << "print one\nprint \"$(1/0)\"\n";
  try {
    interpreter().run_file(path.string());
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what()),
              path.string() + ":2: print: division by zero in expression '1/0'");
  }
  std::filesystem::remove(path);
  EXPECT_EQ(output_, "one\n");
}

TEST_F(InterpreterTest, JumpNeedsADeck) {
  EXPECT_THROW(interpreter().run_command("jump SELF a"), Error);
}

TEST_F(InterpreterTest, EvaluateAndSubstituteUseTheVariables) {
  auto& interp = interpreter();
  interp.variables().set_equal("a", "2.5");
  EXPECT_DOUBLE_EQ(interp.evaluate("v_a*2"), 5.0);
  EXPECT_EQ(interp.substitute("'${a}' $(v_a+1)"), "'2.5' 3.5");
}

TEST_F(InterpreterTest, EchoFromWord) {
  EXPECT_EQ(polydem::script::echo_from_word("both"), polydem::script::Echo::both);
  EXPECT_FALSE(polydem::script::echo_from_word("loud").has_value());
}

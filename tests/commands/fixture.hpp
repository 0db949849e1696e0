#pragma once
// DeckTest: the fixture for command tests. Each test gets a fresh engine -- a Log with the
// screen off that captures every screen line, a Simulation, and an Interpreter with every
// registered command (register_all_commands) -- and feeds it deck text:
//
//   TEST_F(DeckTest, PrintSubstitutesVariables) {
//     run("variable a equal 2.5\n"
//         "print \"a = ${a}\"\n");
//     EXPECT_EQ(output(), "a = 2.5\n");
//   }
//   TEST_F(DeckTest, ShearRejectsUnknownKeyword) {
//     expect_error("shear axial strian 0.4\n", R"(test\.in:1: shear: unknown keyword 'strian')");
//   }
//
//   run(text)                 runs the text as a deck named "test.in"; errors propagate.
//   output()                  everything printed to the screen so far, one '\n' per line
//                             (what goes only to the log file, such as the default echo, is not
//                             in it); clear_output() forgets it.
//   expect_error(text, regex) runs the text and asserts that it throws a polydem::Error whose
//                             message matches the regex (std::regex ECMAScript, searched, so it
//                             may match a part). Other exceptions fail the test as uncaught.
//   write_file(name, text)    writes a file in a fresh directory of this test (removed at the
//                             end) and returns its absolute path, for include/jump/log tests.
//   sim(), interpreter(), log() give the engine itself to inspect or set up.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "script/interpreter.hpp"
#include "script/registry.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

class DeckTest : public ::testing::Test {
protected:
  DeckTest() : sim_(log_), interpreter_(registry_, sim_, log_) {
    log_.set_screen(false);
    log_.set_capture(&captured_);
    polydem::script::register_all_commands(registry_);
  }

  ~DeckTest() override {
    log_.set_capture(nullptr);
    if (!scratch_.empty()) {
      std::error_code ignored;
      std::filesystem::remove_all(scratch_, ignored);
    }
  }

  void run(const std::string& deck_text) { interpreter_.run_text(deck_text, "test.in"); }

  std::string output() const { return captured_; }
  void clear_output() { captured_.clear(); }

  void expect_error(const std::string& deck_text, const std::string& regex) {
    try {
      run(deck_text);
    } catch (const polydem::Error& error) {
      EXPECT_TRUE(std::regex_search(error.what(), std::regex(regex)))
          << "error message: " << error.what() << "\ndoes not match: " << regex;
      return;
    }
    ADD_FAILURE() << "expected a polydem::Error matching '" << regex
                  << "', but the deck ran without error:\n"
                  << deck_text;
  }

  std::string write_file(const std::string& name, const std::string& text) {
    if (scratch_.empty()) {
      const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
      scratch_ = std::filesystem::temp_directory_path() /
                 ("polydem_" + std::string(test->test_suite_name()) + "_" + test->name() + "_" +
                  std::to_string(::getpid()));
      std::filesystem::create_directories(scratch_);
    }
    std::filesystem::path path = scratch_ / name;
    std::ofstream(path) << text;
    return path.string();
  }

  polydem::Simulation& sim() { return sim_; }
  polydem::script::Interpreter& interpreter() { return interpreter_; }
  polydem::Log& log() { return log_; }

private:
  // Declaration order is construction order: the interpreter refers to all of these.
  polydem::Log log_;
  std::string captured_;
  polydem::script::Registry registry_;
  polydem::Simulation sim_;
  polydem::script::Interpreter interpreter_;
  std::filesystem::path scratch_;
};

// The expression grammar, functions and error messages, with a fake context for names.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "script/expression.hpp"
#include "util/error.hpp"

using polydem::Error;

namespace {

class FakeContext : public polydem::script::ExpressionContext {
public:
  std::map<std::string, double> variables{{"a", 2.5}, {"c", 2.0}};
  std::map<std::string, double> keywords{{"step", 100.0}, {"time", 0.5}};

  double variable_value(const std::string& name) override {
    auto found = variables.find(name);
    if (found == variables.end()) throw Error("undefined variable '" + name + "'");
    return found->second;
  }
  bool name_value(const std::string& name, double& value) override {
    auto found = keywords.find(name);
    if (found == keywords.end()) return false;
    value = found->second;
    return true;
  }
};

double eval(const std::string& text) {
  FakeContext context;
  return polydem::script::evaluate_expression(text, context);
}

std::string error_of(const std::string& text) {
  try {
    eval(text);
  } catch (const Error& error) {
    return error.what();
  }
  return "no error";
}

}  // namespace

TEST(Expression, ArithmeticFollowsTheUsualPrecedence) {
  EXPECT_DOUBLE_EQ(eval("1 + 2 * 3"), 7.0);
  EXPECT_DOUBLE_EQ(eval("(1 + 2) * 3"), 9.0);
  EXPECT_DOUBLE_EQ(eval("10 - 4 - 3"), 3.0);
  EXPECT_DOUBLE_EQ(eval("8 / 4 / 2"), 1.0);
  EXPECT_DOUBLE_EQ(eval("200e3 * 2"), 400e3);
  EXPECT_DOUBLE_EQ(eval(".5 + 1.5E1"), 15.5);
}

TEST(Expression, PowerIsRightAssociativeAndTighterThanUnaryMinus) {
  EXPECT_DOUBLE_EQ(eval("2^3^2"), 512.0);
  EXPECT_DOUBLE_EQ(eval("-2^2"), -4.0);
  EXPECT_DOUBLE_EQ(eval("(-2)^2"), 4.0);
  EXPECT_DOUBLE_EQ(eval("2^-1"), 0.5);
  EXPECT_DOUBLE_EQ(eval("--3"), 3.0);
  EXPECT_DOUBLE_EQ(eval("2*-3"), -6.0);
}

TEST(Expression, TheLanguageDecksImmediateValue) {
  EXPECT_DOUBLE_EQ(eval("v_a^2 + sqrt(16)"), 10.25);
}

TEST(Expression, ComparisonsAndLogicGiveOneOrZero) {
  EXPECT_EQ(eval("2.5 > 2"), 1.0);
  EXPECT_EQ(eval("2 >= 2"), 1.0);
  EXPECT_EQ(eval("2 < 2"), 0.0);
  EXPECT_EQ(eval("2 <= 2"), 1.0);
  EXPECT_EQ(eval("1 == 1.0"), 1.0);
  EXPECT_EQ(eval("1 != 1"), 0.0);
  EXPECT_EQ(eval("1 && 0"), 0.0);
  EXPECT_EQ(eval("0 || 3"), 1.0);
  EXPECT_EQ(eval("!0"), 1.0);
  EXPECT_EQ(eval("!2"), 0.0);
  EXPECT_EQ(eval("1 < 2 && 3 > 2 || 0"), 1.0);
  EXPECT_EQ(eval("1 + 1 == 2"), 1.0);
}

TEST(Expression, Functions) {
  EXPECT_DOUBLE_EQ(eval("sqrt(16)"), 4.0);
  EXPECT_DOUBLE_EQ(eval("exp(0)"), 1.0);
  EXPECT_DOUBLE_EQ(eval("ln(exp(2))"), 2.0);
  EXPECT_DOUBLE_EQ(eval("log(1000)"), 3.0);
  EXPECT_DOUBLE_EQ(eval("abs(-3)"), 3.0);
  EXPECT_NEAR(eval("sin(0) + cos(0) + tan(0)"), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(eval("atan2(1, 1)"), std::atan(1.0));
  EXPECT_DOUBLE_EQ(eval("floor(-1.5) + ceil(1.2)"), 0.0);
  EXPECT_DOUBLE_EQ(eval("min(3, 1, 2) + max(3, 7)"), 8.0);
  EXPECT_DOUBLE_EQ(eval("sqrt( 4 ) * max(1,(2))"), 4.0);
}

TEST(Expression, VariablesAndThermoKeywords) {
  EXPECT_DOUBLE_EQ(eval("0.5*v_c"), 1.0);
  EXPECT_DOUBLE_EQ(eval("step + time"), 100.5);
  EXPECT_EQ(error_of("v_nope + 1"), "undefined variable 'nope'");
}

TEST(Expression, ErrorsSayWhatIsWrongAndQuoteTheExpression) {
  EXPECT_EQ(error_of("v_a/0"), "division by zero in expression 'v_a/0'");
  EXPECT_EQ(error_of("sqrt(-1)"), "sqrt of a negative number (-1) in expression 'sqrt(-1)'");
  EXPECT_EQ(error_of("ln(0)"), "ln of a non-positive number (0) in expression 'ln(0)'");
  EXPECT_EQ(error_of("log(-2)"), "log of a non-positive number (-2) in expression 'log(-2)'");
  EXPECT_EQ(error_of("(1 + 2"), "unbalanced parentheses: missing ')' in expression '(1 + 2'");
  EXPECT_EQ(error_of("1 + 2)"), "unbalanced parentheses: unexpected ')' in expression '1 + 2)'");
  EXPECT_EQ(error_of("foo(1)"), "unknown function 'foo' in expression 'foo(1)'");
  EXPECT_EQ(error_of("xyz + 1"), "unknown name 'xyz' in expression 'xyz + 1'");
  EXPECT_EQ(error_of("2 3"), "unexpected '3' in expression '2 3'");
  EXPECT_EQ(error_of("2e"), "unexpected 'e' in expression '2e'");
  EXPECT_EQ(error_of("a = 1"), "unknown name 'a' in expression 'a = 1'");
  EXPECT_EQ(error_of("1 = 1"), "unexpected '= 1' (use '==' to compare) in expression '1 = 1'");
  EXPECT_EQ(error_of(""), "empty expression in expression ''");
  EXPECT_EQ(error_of("   "), "empty expression in expression '   '");
  EXPECT_EQ(error_of("1 +"), "expected a value at the end of the expression in expression '1 +'");
  EXPECT_EQ(error_of("1 + * 2"), "expected a value, found '* 2' in expression '1 + * 2'");
  EXPECT_EQ(error_of("sqrt(1, 2)"), "sqrt() takes 1 argument, got 2 in expression 'sqrt(1, 2)'");
  EXPECT_EQ(error_of("atan2(1)"), "atan2() takes 2 arguments, got 1 in expression 'atan2(1)'");
  EXPECT_EQ(error_of("max(1)"), "max() takes at least 2 arguments, got 1 in expression 'max(1)'");
  EXPECT_EQ(error_of("1e999"), "number out of range '1e999' in expression '1e999'");
}

TEST(Expression, NonFiniteResultsAreErrors) {
  EXPECT_EQ(error_of("exp(1000)"),
            "the result of exp() is not a finite number in expression "
            "'exp(1000)'");
  EXPECT_EQ(error_of("10^400"), "the result of '^' is not a finite number in expression '10^400'");
  EXPECT_EQ(error_of("0^-1"), "the result of '^' is not a finite number in expression '0^-1'");
  EXPECT_EQ(error_of("(-8)^0.5"),
            "the result of '^' is not a finite number in expression "
            "'(-8)^0.5'");
  EXPECT_EQ(error_of("1e300*1e300"),
            "the result of '*' is not a finite number in expression "
            "'1e300*1e300'");
}

TEST(Expression, DeepNestingIsAnErrorNotAStackOverflow) {
  std::string deep = std::string(100000, '(') + "1" + std::string(100000, ')');
  EXPECT_NE(error_of(deep).find("expression nested too deeply"), std::string::npos);
  EXPECT_NE(error_of(std::string(100000, '-') + "1").find("nested too deeply"), std::string::npos);
  std::string towers;
  for (int i = 0; i < 100000; ++i) towers += "2^";
  EXPECT_NE(error_of(towers + "1").find("nested too deeply"), std::string::npos);
  std::string fine = std::string(50, '(') + "1" + std::string(50, ')');
  EXPECT_EQ(eval(fine), 1.0);
}

TEST(Expression, IsFileTellsWhetherAReadableFileExists) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("polydem_is_file_" + std::to_string(::getpid()));
  fs::create_directories(dir / "sub dir");
  std::ofstream(dir / "done.txt") << "1\n";
  std::ofstream(dir / "sub dir" / "r (1).txt") << "1\n";
  std::string done = (dir / "done.txt").string();
  EXPECT_EQ(eval("is_file(" + done + ")"), 1.0);
  EXPECT_EQ(eval("is_file( " + done + " ) + 1"), 2.0);
  EXPECT_EQ(eval("!is_file(" + done + "x)"), 1.0);
  EXPECT_EQ(eval("is_file(" + dir.string() + ")"), 0.0);  // a directory is no file
  EXPECT_EQ(eval("is_file('" + (dir / "sub dir" / "r (1).txt").string() + "')"), 1.0);
  EXPECT_EQ(eval("is_file(\"" + (dir / "sub dir" / "r (2).txt").string() + "\")"), 0.0);
  fs::remove_all(dir);
  EXPECT_EQ(error_of("is_file()"), "is_file() needs a file name in expression 'is_file()'");
  EXPECT_EQ(error_of("is_file(a"),
            "unbalanced parentheses: missing ')' after is_file( in expression 'is_file(a'");
  EXPECT_EQ(error_of("is_file('a'"),
            "unbalanced parentheses: missing ')' after the file name of is_file in expression "
            "'is_file('a''");
}

TEST(Expression, StringsCompareAsTextWithEqualityOperators) {
  EXPECT_EQ(eval("drained == drained"), 1.0);
  EXPECT_EQ(eval("drained != constant_volume"), 1.0);
  EXPECT_EQ(eval("dense_200 == dense_400"), 0.0);
  EXPECT_EQ(eval("'out/a b.txt' == \"out/a b.txt\""), 1.0);
  EXPECT_EQ(eval("(a1 == a1) && (b != c) && 2 > 1"), 1.0);
  EXPECT_EQ(eval("x == x == 1"), 1.0);  // the string comparison gives a number
  EXPECT_EQ(eval("step == 100"), 1.0);  // a thermo keyword stays a number
}

TEST(Expression, AStringWhereANumberIsNeededIsAnError) {
  EXPECT_EQ(error_of("drained == 1"),
            "unknown name 'drained' (as a string it can only be compared with another string) "
            "in expression 'drained == 1'");
  EXPECT_EQ(error_of("1 != drained"),
            "unknown name 'drained' (as a string it can only be compared with another string) "
            "in expression '1 != drained'");
  EXPECT_EQ(error_of("'abc' == step"),
            "cannot compare the string 'abc' with a number in expression ''abc' == step'");
  EXPECT_EQ(error_of("'abc' < 'abd'"),
            "the string 'abc' is not a number: strings can only be compared with == or != to "
            "another string in expression ''abc' < 'abd''");
  EXPECT_EQ(error_of("drained"), "unknown name 'drained' in expression 'drained'");
  EXPECT_EQ(error_of("'open == 1"), "unterminated string: missing ' in expression ''open == 1'");
}

// The variable command: the four styles and their LAMMPS redefinition rules.
#include "fixture.hpp"

TEST_F(DeckTest, EqualVariableIsEvaluatedWhenReferenced) {
  run(R"(variable a equal 2.5
variable b equal v_a*4
print "${b}"
variable a equal 3
print "${b}"
)");
  EXPECT_EQ(output(), "10\n12\n");
}

TEST_F(DeckTest, EqualFormulaMayBeSeveralWords) {
  run("variable a equal 1 + 2 * 3\nprint ${a}\n");
  EXPECT_EQ(output(), "7\n");
}

TEST_F(DeckTest, StringVariableKeepsItsTextAsWritten) {
  run("variable name string polydem\nvariable two string 200e3 and more\n"
      "print \"${name}|${two}\"\n");
  EXPECT_EQ(output(), "polydem|200e3 and more\n");
}

TEST_F(DeckTest, StringVariableIsReplacedWhenRedefined) {
  run("variable s string one\nvariable s string two\nprint ${s}\n");
  EXPECT_EQ(output(), "two\n");
}

TEST_F(DeckTest, IndexVariableGivesTheWordAsWrittenNotTheNumber) {
  run("variable p index 200e3 400e3\nprint \"p=${p} $(v_p)\"\n");
  EXPECT_EQ(output(), "p=200e3 200000\n");
}

TEST_F(DeckTest, RedefiningAnIndexVariableIsIgnored) {
  run("variable p index 1 2\nvariable p index 7 8\nprint ${p}\n");
  EXPECT_EQ(output(), "1\n");
}

TEST_F(DeckTest, CommandLineIndexValueWinsOverTheDecksOwn) {
  ASSERT_TRUE(interpreter().variables().add_index("pc", {"400e3"}));
  run("variable pc index 200e3\nprint ${pc}\n");
  EXPECT_EQ(output(), "400e3\n");
}

TEST_F(DeckTest, LoopVariableCountsFromOneOrFromN1) {
  run("variable i loop 3\nvariable j loop 5 6\nprint \"${i} ${j} $(v_i + v_j)\"\n");
  EXPECT_EQ(output(), "1 5 6\n");
}

TEST_F(DeckTest, DeletedVariableIsUndefined) {
  run("variable a equal 1\nvariable a delete\nvariable never delete\n");
  expect_error("print ${a}\n", R"(test\.in:1: print: undefined variable 'a')");
}

TEST_F(DeckTest, IndexVariableCannotBecomeEqual) {
  expect_error("variable p index 1\nvariable p equal 2\n",
               R"(test\.in:2: variable: variable 'p' exists as index style and cannot be )"
               R"(redefined as equal)");
}

TEST_F(DeckTest, VariableReferringToItselfIsAnErrorNamingTheCycle) {
  expect_error("variable a equal v_a+1\nprint ${a}\n",
               R"(test\.in:2: print: variable 'a' refers to itself: a -> a)");
  expect_error("variable x equal v_y\nvariable y equal 2*v_x\nprint $(v_x)\n",
               R"(variable 'x' refers to itself: x -> y -> x)");
}

TEST_F(DeckTest, NonNumericStringInAnExpressionIsAnError) {
  expect_error("variable s string abc\nprint $(v_s+1)\n", R"(variable 's' is 'abc', not a number)");
}

TEST_F(DeckTest, VariableCommandRejectsBadWords) {
  expect_error("variable a\n", R"(test\.in:1: variable: expected 2 arguments: variable NAME)");
  expect_error("variable a equal\n", R"(expected 3 arguments)");
  expect_error("variable a fancy 1\n", R"(unknown variable style 'fancy')");
  expect_error("variable a-b equal 1\n", R"(invalid variable name 'a-b')");
  expect_error("variable i loop 0\n", R"(loop variable 'i' needs N >= 1)");
  expect_error("variable i loop 5 2\n", R"(the first value must not exceed the last)");
  expect_error("variable i loop 2.5\n", R"(expected an integer for 'N', got '2.5')");
  expect_error("variable i loop 1 2 3\n", R"(unexpected argument '3')");
}

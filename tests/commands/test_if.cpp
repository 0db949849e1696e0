// The if command: branches, run-time substitution, and commands that steer the deck.
#include "fixture.hpp"

TEST_F(DeckTest, IfRunsThenOrElse) {
  run(R"(variable a equal 2.5
if "${a} > 2" then "print 'a is big'" else "print 'a is small'"
if "v_a > 3" then "print 'a is big'" else "print 'a is small'"
)");
  EXPECT_EQ(output(), "a is big\na is small\n");
}

TEST_F(DeckTest, IfPicksTheFirstTrueElifAndRunsAllItsCommands) {
  run(R"(variable x equal 5
if "v_x < 1" then "print one" elif "v_x < 10" then "print two" "print two-b" elif "1" then "print three" else "print four"
)");
  EXPECT_EQ(output(), "two\ntwo-b\n");
}

TEST_F(DeckTest, IfWithoutATrueBranchDoesNothing) {
  run("if \"0\" then \"print no\" elif \"1 == 2\" then \"print no\"\nprint end\n");
  EXPECT_EQ(output(), "end\n");
}

TEST_F(DeckTest, IfDoesNotEvaluateConditionsAfterTheTrueOne) {
  run("if \"1\" then \"print yes\" elif \"v_undefined > 0\" then \"print no\"\n");
  EXPECT_EQ(output(), "yes\n");
}

TEST_F(DeckTest, IfCommandsAreSubstitutedWhenTheyRun) {
  run("variable i equal 1\nif \"1\" then \"variable i equal 2\" \"print ${i}\"\n");
  EXPECT_EQ(output(), "2\n");
}

TEST_F(DeckTest, IfCanEndALoopWithJump) {
  run(R"(variable n loop 10
label loop
  print ${n}
  if "v_n >= 3" then "jump SELF done"
  next n
jump SELF loop
label done
print done
)");
  EXPECT_EQ(output(), "1\n2\n3\ndone\n");
}

TEST_F(DeckTest, ErrorsInIfCommandsNameTheIf) {
  expect_error("if \"1\" then \"print ${x}\"\n",
               R"(^test\.in:1: if: print: undefined variable 'x'$)");
  expect_error(
      "if \"1\" then \"prnt hi\"\n",
      R"(^test\.in:1: if: unknown command 'prnt' \(available: .*; did you mean 'print'\?\)$)");
  expect_error("if \"1/0\" then \"print hi\"\n",
               R"(^test\.in:1: if: division by zero in expression '1/0'$)");
}

TEST_F(DeckTest, MalformedIfIsRejectedBeforeAnythingRuns) {
  expect_error("if \"1\" then\n", R"(test\.in:1: if: expected 3 arguments: if COND then)");
  expect_error("if \"1\" print hi\n", R"(expected 'then' after the condition "1")");
  expect_error("if \"1\" them \"print hi\"\n", R"(expected 'then' after the condition "1")");
  expect_error("if \"1\" then \"print a\" else \"print b\" elif \"1\" then \"print c\"\n",
               R"('elif' after 'else': else must be the last branch)");
  expect_error("if \"1\" then \"print a\" else\n", R"('else' needs more words)");
  expect_error("if \"1\" then \"print a\" elif \"0\" then\n",
               R"('then' needs at least one command)");
  EXPECT_EQ(output(), "");
}

TEST_F(DeckTest, IfComparesStringsAsLammpsDoes) {
  run(R"(variable mode index constant_volume
if "${mode} == drained" then "print drained" elif "${mode} == constant_volume" then "print cv"
if "'${mode}' != 'drained'" then "print undrained"
)");
  EXPECT_EQ(output(), "cv\nundrained\n");
}

TEST_F(DeckTest, IfSkipsWorkWhoseResultFileExists) {
  std::string result = write_file("member_2.txt", "done\n");
  std::string folder = result.substr(0, result.rfind('/'));
  run("variable m loop 3\nlabel member\n"
      "if \"is_file(" +
      folder +
      "/member_${m}.txt)\" then \"print 'skip ${m}'\" \"jump SELF done\"\n"
      "print \"run ${m}\"\nlabel done\nnext m\njump SELF member\n");
  EXPECT_EQ(output(), "run 1\nskip 2\nrun 3\n");
}

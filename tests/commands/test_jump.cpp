// The jump command: SELF and FILE, with and without a label, and the skip after an exhausted next.
#include "fixture.hpp"

TEST_F(DeckTest, JumpSelfForwardSkipsLines) {
  run("print one\njump SELF end\nprint skipped\nlabel end\nprint two\n");
  EXPECT_EQ(output(), "one\ntwo\n");
}

TEST_F(DeckTest, JumpSelfBackMakesALoopThatNextEnds) {
  run(R"(variable p index 200e3 400e3 800e3
label loop
  print "pressure ${p}"
  next p
jump SELF loop
print "after loop"
)");
  EXPECT_EQ(output(), "pressure 200e3\npressure 400e3\npressure 800e3\nafter loop\n");
}

TEST_F(DeckTest, JumpWithoutLabelRestartsTheFile) {
  run("variable i loop 2\nprint ${i}\nnext i\njump SELF\nprint end\n");
  EXPECT_EQ(output(), "1\n2\nend\n");
}

TEST_F(DeckTest, OnlyTheFirstJumpAfterAnExhaustedNextIsSkipped) {
  run("variable i index a\nnext i\njump SELF one\nprint between\njump SELF two\n"
      "label one\nprint one\nlabel two\nprint two\n");
  EXPECT_EQ(output(), "between\ntwo\n");
}

TEST_F(DeckTest, JumpToAMissingLabelNamesTheLabelAndTheFile) {
  expect_error("print a\njump SELF nowhere\n",
               R"(^test\.in:2: jump: label 'nowhere' not found in test\.in$)");
}

TEST_F(DeckTest, JumpToAFileReadsItInsteadOfTheCurrentOne) {
  std::string next_file = write_file("next.in", "print no\nlabel go\nprint \"in next file\"\n");
  run("jump " + next_file + " go\nprint \"never: jump FILE does not come back\"\n");
  EXPECT_EQ(output(), "in next file\n");
}

TEST_F(DeckTest, JumpToAMissingFileOrLabelInAFileIsAnError) {
  std::string other = write_file("other.in", "print x\n");
  expect_error("jump nope_missing.in\n", R"(test\.in:1: jump: cannot open jump file)");
  expect_error("jump " + other + " where\n", R"(label 'where' not found in .*other\.in)");
}

TEST_F(DeckTest, JumpRejectsBadArguments) {
  expect_error("jump\n", R"(expected 1 argument: jump SELF\|FILE \[LABEL\])");
  expect_error("jump SELF a b\n", R"(unexpected argument 'b')");
}

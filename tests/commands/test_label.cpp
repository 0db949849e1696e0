// The label command: a mark for jump that does nothing when it runs.
#include "fixture.hpp"

TEST_F(DeckTest, LabelDoesNothingWhenItRuns) {
  run("print before\nlabel here\nprint after\n");
  EXPECT_EQ(output(), "before\nafter\n");
}

TEST_F(DeckTest, JumpFindsTheFirstLabelOfThatName) {
  run("jump SELF target\nprint skipped\nlabel target\nprint first\nquit\n"
      "label target\nprint second\n");
  EXPECT_EQ(output(), "first\n");
}

TEST_F(DeckTest, LabelNeedsExactlyOneName) {
  expect_error("label\n", R"(test\.in:1: label: expected 1 argument: label NAME)");
  expect_error("label a b\n", R"(test\.in:1: label: unexpected argument 'b')");
}

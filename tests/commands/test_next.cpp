// The next command: advancing index and loop variables, deleting exhausted ones.
#include "fixture.hpp"

TEST_F(DeckTest, NextAdvancesIndexAndLoopVariables) {
  run("variable p index a b c\nvariable i loop 3\nnext p\nnext i\nprint \"${p} ${i}\"\n"
      "next p i\nprint \"${p} ${i}\"\n");
  EXPECT_EQ(output(), "b 2\nc 3\n");
}

TEST_F(DeckTest, ExhaustedVariableIsDeleted) {
  run("variable p index only\nnext p\n");
  EXPECT_EQ(interpreter().variables().find("p"), nullptr);
  expect_error("print ${p}\n", R"(undefined variable 'p')");
}

TEST_F(DeckTest, NestedLoopsRedefineTheInnerVariable) {
  run(R"deck(variable r loop 2
label rows
  variable c loop 2
  label cols
    print "cell ${r} ${c} at $(0.5*v_c)"
    next c
  jump SELF cols
  next r
jump SELF rows
)deck");
  EXPECT_EQ(output(), "cell 1 1 at 0.5\ncell 1 2 at 1\ncell 2 1 at 0.5\ncell 2 2 at 1\n");
}

TEST_F(DeckTest, NextNeedsADefinedIndexOrLoopVariable) {
  expect_error("next\n", R"(test\.in:1: next: expected 1 argument)");
  expect_error("next nope\n", R"(test\.in:1: next: undefined variable 'nope')");
  expect_error("variable e equal 1\nnext e\n",
               R"(variable 'e' is equal style; only index, loop, universe and uloop variables)");
}

TEST_F(DeckTest, NextMovesEveryVariableOfASweepTogetherAndEndsTheLoop) {
  run(R"(variable m uloop 2 pad
variable tag universe first second
label member
print "${m} ${tag}"
next tag m
jump SELF member
print done
)");
  EXPECT_EQ(output(), "1 first\n2 second\ndone\n");
  EXPECT_EQ(interpreter().variables().find("tag"), nullptr);
}

TEST_F(DeckTest, NextMustNameEverySweepVariableAndNoOtherStyle) {
  expect_error("variable m uloop 2\nvariable p universe a b\nnext m\n",
               R"(test\.in:3: next: next must name every universe and uloop variable, since )"
               R"(they move together \(missing 'p'\))");
  expect_error("variable q uloop 2\nvariable i index a b\nnext q i\n",
               R"(next cannot mix universe or uloop variables with other styles \('i' is index)");
  expect_error("variable w world a\nnext w\n", R"(variable 'w' is world style; only index)");
}

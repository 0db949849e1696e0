// The clear command: resets the simulation, keeps the deck's own state.
#include "fixture.hpp"

TEST_F(DeckTest, ClearKeepsVariablesAndTheEchoSetting) {
  run("variable a equal 2.5\nvariable p index x y\necho screen\nclear\nprint \"${a} ${p}\"\n");
  EXPECT_EQ(output(), "clear\nprint \"${a} ${p}\"\n2.5 x\n");
  EXPECT_EQ(interpreter().echo(), polydem::script::Echo::screen);
}

TEST_F(DeckTest, ClearKeepsThePositionInALoop) {
  run("variable i loop 2\nlabel again\nclear\nprint ${i}\nnext i\njump SELF again\n");
  EXPECT_EQ(output(), "1\n2\n");
}

TEST_F(DeckTest, ClearTakesNoArguments) {
  expect_error("clear all\n", R"(^test\.in:1: clear: unexpected argument 'all' \(at most 0 )"
                              R"(arguments\): clear$)");
}

TEST_F(DeckTest, ClearRestoresTheDefaultStorageSort) {
  run("atom_modify sort 5 0.001\nclear\n");
  EXPECT_EQ(sim().sort_every(), polydem::kDefaultSortEvery);
  EXPECT_EQ(sim().sort_bin(), 0.0);
}

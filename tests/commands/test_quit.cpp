// The quit command: stops the deck (and the decks that include it) with a status.
#include "fixture.hpp"

TEST_F(DeckTest, QuitStopsTheDeckWithStatusZero) {
  run("print before\nquit\nprint after\n");
  EXPECT_EQ(output(), "before\n");
  EXPECT_TRUE(interpreter().quit_requested());
  EXPECT_EQ(interpreter().exit_status(), 0);
}

TEST_F(DeckTest, QuitGivesItsStatus) {
  run("quit 3\n");
  EXPECT_EQ(interpreter().exit_status(), 3);
}

TEST_F(DeckTest, QuitInAnIncludedFileStopsTheIncludingDeckToo) {
  std::string included = write_file("stop.in", "print inside\nquit 2\nprint not_inside\n");
  run("include " + included + "\nprint not_after\n");
  EXPECT_EQ(output(), "inside\n");
  EXPECT_EQ(interpreter().exit_status(), 2);
}

TEST_F(DeckTest, QuitInIfSkipsTheRemainingCommands) {
  run("if \"1\" then \"quit 1\" \"print no\"\nprint no\n");
  EXPECT_EQ(output(), "");
  EXPECT_EQ(interpreter().exit_status(), 1);
}

TEST_F(DeckTest, QuitRejectsBadStatus) {
  expect_error("quit -1\n", R"(test\.in:1: quit: the exit status must be 0 to 255, got -1)");
  expect_error("quit 256\n", R"(the exit status must be 0 to 255, got 256)");
  expect_error("quit soon\n", R"(expected an integer for 'STATUS', got 'soon')");
  expect_error("quit 1 2\n", R"(unexpected argument '2')");
}

// The include command: the included file shares the variables, errors keep the include chain.
#include "fixture.hpp"

TEST_F(DeckTest, IncludedFileSeesTheVariablesAndTheDeckGoesOn) {
  std::string included =
      write_file("inc.in", "print \"included sees a = ${a}\"\nvariable b equal 7\n");
  run("variable a equal 2.5\ninclude " + included + "\nprint \"back, b = ${b}\"\n");
  EXPECT_EQ(output(), "included sees a = 2.5\nback, b = 7\n");
}

TEST_F(DeckTest, MissingIncludeFileIsAnError) {
  expect_error("include nope_not_here.in\n",
               R"(^test\.in:1: include: cannot open include file 'nope_not_here\.in'$)");
}

TEST_F(DeckTest, ErrorInIncludedFileKeepsTheIncludeChain) {
  std::string inner = write_file("inner.in", "\nprint \"${zz}\"\n");
  std::string outer = write_file("outer.in", "include " + inner + "\n");
  expect_error("print start\ninclude " + outer + "\n",
               R"(^test\.in:2: include: .*outer\.in:1: include: .*inner\.in:2: print: )"
               R"(undefined variable 'zz'$)");
}

TEST_F(DeckTest, FileIncludingItselfStopsAtTheNestingLimit) {
  std::string path = write_file("self.in", "");
  write_file("self.in", "include " + path + "\n");
  expect_error("include " + path + "\n", R"(nested more than 64 levels deep)");
}

TEST_F(DeckTest, JumpSelfInAnIncludedFileStaysInThatFile) {
  std::string included = write_file("loop.in",
                                    "variable i loop 2\nlabel again\nprint \"in ${i}\"\n"
                                    "next i\njump SELF again\n");
  run("include " + included + "\nprint done\n");
  EXPECT_EQ(output(), "in 1\nin 2\ndone\n");
}

TEST_F(DeckTest, IncludeNeedsExactlyOneFile) {
  expect_error("include\n", R"(expected 1 argument: include FILE)");
  expect_error("include a b\n", R"(unexpected argument 'b')");
}

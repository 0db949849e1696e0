// Logical lines, comments and words: the first stage of reading a deck.
#include <gtest/gtest.h>

#include "script/lexer.hpp"
#include "util/error.hpp"

using polydem::Error;
using polydem::script::split_lines;
using polydem::script::split_words;
using polydem::script::strip_comment;
using Words = std::vector<std::string>;

TEST(Lexer, SplitLinesNumbersPhysicalLines) {
  auto lines = split_lines("a\n\nb\r\nc");
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].number, 1);
  EXPECT_EQ(lines[2].text, "b");  // '\r' dropped
  EXPECT_EQ(lines[3].number, 4);
  EXPECT_EQ(lines[3].text, "c");
}

TEST(Lexer, AmpersandContinuesTheLineWithNothingInserted) {
  auto lines = split_lines("print \"a long line that is &\ncontinued\"\nnext line");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].text, "print \"a long line that is continued\"");
  EXPECT_EQ(lines[0].number, 1);
  EXPECT_EQ(lines[1].number, 3);
}

TEST(Lexer, AmpersandFollowedByBlanksStillContinuesOverSeveralLines) {
  auto lines = split_lines("a &  \nb &\t\nc\n");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].text, "a b c");
}

TEST(Lexer, AmpersandInsideTheLineDoesNotContinue) {
  auto lines = split_lines("a & b\nc\n");
  EXPECT_EQ(lines.size(), 2u);
}

TEST(Lexer, OpenTripleQuoteContinuesWithTheLineBreakKept) {
  auto lines = split_lines("print \"\"\"first\nsecond\"\"\"\nprint x\n");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].text, "print \"\"\"first\nsecond\"\"\"");
  EXPECT_EQ(split_words(lines[0].text), (Words{"print", "first\nsecond"}));
  EXPECT_EQ(lines[1].number, 3);
}

TEST(Lexer, TripleQuoteInACommentDoesNotContinue) {
  EXPECT_EQ(split_lines("print x # \"\"\" \nprint y\n").size(), 2u);
}

TEST(Lexer, CommentStartsAtTheFirstHashOutsideQuotes) {
  EXPECT_EQ(strip_comment("print x # a comment"), "print x ");
  EXPECT_EQ(strip_comment("print \"# not a comment\" # but this"), "print \"# not a comment\" ");
  EXPECT_EQ(strip_comment("print 'it''s' x"), "print 'it''s' x");
  EXPECT_EQ(strip_comment("a#b"), "a");
  EXPECT_EQ(strip_comment("# whole line"), "");
  EXPECT_EQ(strip_comment("print x # don't \" mind quotes here"), "print x ");
}

TEST(Lexer, QuotesMakeOneWordAndAreRemoved) {
  EXPECT_EQ(split_words("print \"b = ${b}\"  screen no"),
            (Words{"print", "b = ${b}", "screen", "no"}));
  EXPECT_EQ(split_words("if \"${a} > 2\" then \"print 'a is big'\""),
            (Words{"if", "${a} > 2", "then", "print 'a is big'"}));
  EXPECT_EQ(split_words("print \"\"\"with \"inner\" quotes\"\"\""),
            (Words{"print", "with \"inner\" quotes"}));
  EXPECT_EQ(split_words("print \"\""), (Words{"print", ""}));
  EXPECT_EQ(split_words("   "), Words{});
}

TEST(Lexer, QuoteInsideAWordIsAnOrdinaryCharacter) {
  EXPECT_EQ(split_words("print don't"), (Words{"print", "don't"}));
  EXPECT_EQ(split_words("a\"b c\""), (Words{"a\"b", "c\""}));
}

TEST(Lexer, UnbalancedQuotesAreErrors) {
  EXPECT_THROW(split_words("print \"abc"), Error);
  EXPECT_THROW(split_words("print 'abc"), Error);
  EXPECT_THROW(split_words("print \"\"\"abc\"\""), Error);
  EXPECT_THROW(strip_comment("print \"abc # x"), Error);
  try {
    split_words("print \"abc");
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "unbalanced quotes: no closing \" for the quote opened at column 7");
  }
}

TEST(Lexer, ClosingQuoteMustBeFollowedByABlank) {
  try {
    split_words("print \"a\"b");
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(),
                 "a closing quote must be followed by a blank, found 'b' at column 10");
  }
}

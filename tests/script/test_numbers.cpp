// Number words and number formatting shared by the whole interpreter.
#include <gtest/gtest.h>

#include "script/numbers.hpp"

using polydem::script::format_number;
using polydem::script::read_integer;
using polydem::script::read_number;

TEST(Numbers, ReadNumberAcceptsDeckNotation) {
  EXPECT_EQ(read_number("200e3"), 200000.0);
  EXPECT_EQ(read_number("-1.5E-3"), -0.0015);
  EXPECT_EQ(read_number("+.5"), 0.5);
  EXPECT_EQ(read_number("5."), 5.0);
  EXPECT_EQ(read_number("0"), 0.0);
}

TEST(Numbers, ReadNumberRejectsAnythingElse) {
  for (const char* word : {"", "-", ".", "e3", "1e", "1e+", "1.2.3", "abc", "inf", "nan", "0x10",
                           " 1", "1 ", "1,5", "1e999", "--1"}) {
    EXPECT_FALSE(read_number(word).has_value()) << "'" << word << "'";
  }
}

TEST(Numbers, ReadIntegerAcceptsOnlyWholeNumbersThatFit) {
  EXPECT_EQ(read_integer("42"), 42);
  EXPECT_EQ(read_integer("-7"), -7);
  EXPECT_EQ(read_integer("+3"), 3);
  for (const char* word : {"", "+", "2.5", "1e3", "12a", "99999999999999999999999"}) {
    EXPECT_FALSE(read_integer(word).has_value()) << "'" << word << "'";
  }
}

TEST(Numbers, FormatNumberPrintsLikePercent15g) {
  EXPECT_EQ(format_number(0.5), "0.5");
  EXPECT_EQ(format_number(10.25), "10.25");
  EXPECT_EQ(format_number(10.0), "10");
  EXPECT_EQ(format_number(200e3), "200000");
  EXPECT_EQ(format_number(0.1 + 0.2), "0.3");
  EXPECT_EQ(format_number(1e20), "1e+20");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(-2.5), "-2.5");
}

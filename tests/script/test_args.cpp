// The shared keyword parser: every simulation command reports its argument errors through it.
#include <gtest/gtest.h>

#include "script/args.hpp"
#include "util/error.hpp"

using polydem::Error;
using polydem::script::Args;
using polydem::script::Keywords;
using polydem::script::kVariadic;

namespace {

template <typename Body>
std::string error_of(Body&& body) {
  try {
    body();
  } catch (const Error& error) {
    return error.what();
  }
  return "no error";
}

const Args kShear = {"axial", "rate", "1.0", "strain", "0.40", "sigma3", "200e3"};

Keywords shear_keywords(const Args& args) {
  return Keywords(args, 1,
                  {{"rate", 1},
                   {"strain", 1},
                   {"sigma3", 1},
                   {"shapes", kVariadic},
                   {"verbose", 0},
                   {"box", 4}});
}

}  // namespace

TEST(Args, ParseNumberAndIntegerNameTheArgument) {
  EXPECT_DOUBLE_EQ(polydem::script::parse_number("200e3", "sigma3"), 200e3);
  EXPECT_EQ(polydem::script::parse_integer("-12", "seed"), -12);
  EXPECT_EQ(error_of([] { polydem::script::parse_number("abc", "strain"); }),
            "expected a number for 'strain', got 'abc'");
  EXPECT_EQ(error_of([] { polydem::script::parse_integer("2.5", "seed"); }),
            "expected an integer for 'seed', got '2.5'");
}

TEST(Args, RequireArgsGivesTheUsage) {
  EXPECT_NO_THROW(polydem::script::require_args({"a", "b"}, 2, "cmd A B"));
  EXPECT_EQ(error_of([] { polydem::script::require_args({"a"}, 2, "cmd A B"); }),
            "expected 2 arguments: cmd A B");
  EXPECT_EQ(error_of([] { polydem::script::require_args({}, 1, "cmd A"); }),
            "expected 1 argument: cmd A");
  EXPECT_EQ(error_of([] {
              polydem::script::require_at_most_args({"a", "b"}, 1, "cmd A");
            }),
            "unexpected argument 'b' (at most 1 argument): cmd A");
}

TEST(Args, ParseYesNo) {
  EXPECT_TRUE(polydem::script::parse_yes_no("yes", "screen"));
  EXPECT_FALSE(polydem::script::parse_yes_no("no", "screen"));
  EXPECT_EQ(error_of([] { polydem::script::parse_yes_no("Yes", "screen"); }),
            "expected yes or no for 'screen', got 'Yes'");
}

TEST(Args, KeywordsReadValuesAfterTheFixedArguments) {
  Keywords keywords = shear_keywords(kShear);
  EXPECT_TRUE(keywords.has("rate"));
  EXPECT_FALSE(keywords.has("verbose"));
  EXPECT_DOUBLE_EQ(keywords.number("strain", 0.0), 0.40);
  EXPECT_DOUBLE_EQ(keywords.number("sigma3", 0.0), 200e3);
  EXPECT_EQ(keywords.word("rate", "x"), "1.0");
  EXPECT_EQ(keywords.values("sigma3"), std::vector<std::string>{"200e3"});
}

TEST(Args, AbsentKeywordsGiveTheFallback) {
  Keywords keywords(Args{"x"}, 1, {{"rate", 1}, {"n", 1}, {"name", 1}});
  EXPECT_DOUBLE_EQ(keywords.number("rate", 2.5), 2.5);
  EXPECT_EQ(keywords.integer("n", 7), 7);
  EXPECT_EQ(keywords.word("name", "none"), "none");
  EXPECT_EQ(error_of([&] { keywords.values("rate"); }), "missing keyword 'rate'");
}

TEST(Args, UnknownKeywordIsNamedWithTheValidOnesAndTheClosest) {
  Args args = {"axial", "rate", "1.0", "strian", "0.40"};
  EXPECT_EQ(error_of([&] { shear_keywords(args); }),
            "unknown keyword 'strian' (available: rate, strain, sigma3, shapes, verbose, box; "
            "did you mean 'strain'?)");
  Args far = {"axial", "colour", "red"};
  EXPECT_EQ(error_of([&] { shear_keywords(far); }),
            "unknown keyword 'colour' (available: rate, strain, sigma3, shapes, verbose, box)");
}

TEST(Args, MissingValueIsReported) {
  EXPECT_EQ(error_of([] {
              shear_keywords({"axial", "strain", "0.4", "rate"});
            }),
            "keyword 'rate' needs 1 value");
  EXPECT_EQ(error_of([] {
              shear_keywords({"axial", "box", "0", "1", "2"});
            }),
            "keyword 'box' needs 4 values");
}

TEST(Args, WrongTypeIsReportedWhenTheValueIsRead) {
  Keywords keywords = shear_keywords({"axial", "strain", "abc", "rate", "1.5"});
  EXPECT_EQ(error_of([&] { keywords.number("strain", 0.0); }),
            "expected a number for 'strain', got 'abc'");
  EXPECT_EQ(error_of([&] { keywords.integer("rate", 0); }),
            "expected an integer for 'rate', got '1.5'");
}

TEST(Args, DuplicatedKeywordIsReported) {
  EXPECT_EQ(error_of([] {
              shear_keywords({"axial", "rate", "1", "rate", "2"});
            }),
            "keyword 'rate' given twice");
}

TEST(Args, VariadicKeywordTakesWordsUpToTheNextKeyword) {
  Keywords keywords =
      shear_keywords({"random", "shapes", "A10", "B08", "C06", "verbose", "rate", "2"});
  EXPECT_EQ(keywords.values("shapes"), (std::vector<std::string>{"A10", "B08", "C06"}));
  EXPECT_TRUE(keywords.has("verbose"));
  EXPECT_TRUE(keywords.values("verbose").empty());
  EXPECT_DOUBLE_EQ(keywords.number("rate", 0.0), 2.0);
  Keywords at_end = shear_keywords({"random", "shapes", "A10", "B08"});
  EXPECT_EQ(at_end.values("shapes").size(), 2u);
}

TEST(Args, VariadicKeywordNeedsAtLeastOneValue) {
  EXPECT_EQ(error_of([] {
              shear_keywords({"random", "shapes", "rate", "1"});
            }),
            "keyword 'shapes' needs at least 1 value");
  EXPECT_EQ(error_of([] {
              shear_keywords({"random", "shapes"});
            }),
            "keyword 'shapes' needs at least 1 value");
}

TEST(Args, FixedCountTakesTheNextWordsEvenIfTheyLookLikeKeywords) {
  // Positional on purpose: "rate strain" is then reported as a wrong type for 'rate'.
  Keywords keywords = shear_keywords({"axial", "rate", "strain", "strain", "0.1"});
  EXPECT_EQ(error_of([&] { keywords.number("rate", 0.0); }),
            "expected a number for 'rate', got 'strain'");
}

TEST(Args, FlagKeywordHasNoValueToRead) {
  Keywords keywords = shear_keywords({"axial", "verbose"});
  EXPECT_EQ(error_of([&] { keywords.word("verbose", ""); }), "keyword 'verbose' takes no value");
}

TEST(Args, KeywordsStartAtTheGivenIndex) {
  Keywords keywords(Args{"rate", "x"}, 2, {{"rate", 1}});
  EXPECT_FALSE(keywords.has("rate"));
  Keywords beyond(Args{"a"}, 5, {{"rate", 1}});
  EXPECT_FALSE(beyond.has("rate"));
}

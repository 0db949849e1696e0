// ${NAME} and $(EXPR) substitution, with a fake source that records what was asked.
#include <gtest/gtest.h>

#include <map>

#include "script/substitution.hpp"
#include "util/error.hpp"

using polydem::Error;
using polydem::script::Quotes;
using polydem::script::substitute;

namespace {

class FakeSource : public polydem::script::SubstitutionSource {
public:
  std::map<std::string, std::string> variables{{"a", "2.5"}, {"name", "polydem"}, {"q", "\"x\""}};
  std::vector<std::string> expressions;

  std::string variable_text(const std::string& name) override {
    auto found = variables.find(name);
    if (found == variables.end()) throw Error("undefined variable '" + name + "'");
    return found->second;
  }
  std::string immediate_text(const std::string& expression) override {
    expressions.push_back(expression);
    return "<" + expression + ">";
  }
};

}  // namespace

TEST(Substitution, ReplacesVariablesAndImmediateExpressions) {
  FakeSource source;
  EXPECT_EQ(substitute("a=${a} n=${name}", source, Quotes::ignore), "a=2.5 n=polydem");
  EXPECT_EQ(substitute("x $(v_a^2 + sqrt(16)) y", source, Quotes::ignore),
            "x <v_a^2 + sqrt(16)> y");
  EXPECT_EQ(source.expressions, std::vector<std::string>{"v_a^2 + sqrt(16)"});
}

TEST(Substitution, RespectingQuotesLeavesQuotedTextAlone) {
  FakeSource source;
  EXPECT_EQ(substitute("print \"${a}\" ${a} '${a}' \"\"\"${a}\"\"\"", source, Quotes::respect),
            "print \"${a}\" 2.5 '${a}' \"\"\"${a}\"\"\"");
  EXPECT_EQ(substitute("print \"${a}\"", source, Quotes::ignore), "print \"2.5\"");
}

TEST(Substitution, QuoteCharacterInsideAWordDoesNotProtect) {
  FakeSource source;
  EXPECT_EQ(substitute("x\"${a}\"", source, Quotes::respect), "x\"2.5\"");
}

TEST(Substitution, SubstitutedTextIsNotScannedAgain) {
  FakeSource source;
  source.variables["loop"] = "${loop}";
  EXPECT_EQ(substitute("${loop}", source, Quotes::ignore), "${loop}");
}

TEST(Substitution, BadReferencesAreErrors) {
  FakeSource source;
  EXPECT_THROW(substitute("${nope}", source, Quotes::ignore), Error);
  EXPECT_THROW(substitute("${a", source, Quotes::ignore), Error);
  EXPECT_THROW(substitute("${}", source, Quotes::ignore), Error);
  EXPECT_THROW(substitute("$(1+(2)", source, Quotes::ignore), Error);
  try {
    substitute("cost $x", source, Quotes::ignore);
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "'$' must start ${NAME} or $(EXPRESSION); found '$x'");
  }
  EXPECT_THROW(substitute("end $", source, Quotes::ignore), Error);
}

TEST(Substitution, ImmediateExpressionMayContainParentheses) {
  FakeSource source;
  EXPECT_EQ(substitute("$((1+2)*(3))!", source, Quotes::ignore), "<(1+2)*(3)>!");
}

TEST(Substitution, ResultLongerThanTheLimitIsAnError) {
  FakeSource source;
  source.variables["big"] = std::string(100, 'x');
  EXPECT_EQ(substitute("${big}", source, Quotes::ignore, 100).size(), 100u);
  EXPECT_THROW(substitute("${big}${big}", source, Quotes::ignore, 150), Error);
}

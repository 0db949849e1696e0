// The variable store and the evaluator that gives variables their values.
#include <gtest/gtest.h>

#include "script/evaluator.hpp"
#include "script/variables.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

using polydem::Error;
using polydem::script::Evaluator;
using polydem::script::Variables;
using polydem::script::VariableStyle;

TEST(Variables, IndexAdvancesAndIsDeletedWhenExhausted) {
  Variables variables;
  ASSERT_TRUE(variables.add_index("p", {"200e3", "400e3"}));
  EXPECT_EQ(current_text(*variables.find("p")), "200e3");
  EXPECT_TRUE(variables.advance("p"));
  EXPECT_EQ(current_text(*variables.find("p")), "400e3");
  EXPECT_FALSE(variables.advance("p"));
  EXPECT_EQ(variables.find("p"), nullptr);
}

TEST(Variables, LoopRunsFromFirstToLast) {
  Variables variables;
  ASSERT_TRUE(variables.add_loop("i", 4, 5));
  EXPECT_EQ(current_text(*variables.find("i")), "4");
  EXPECT_TRUE(variables.advance("i"));
  EXPECT_EQ(current_text(*variables.find("i")), "5");
  EXPECT_FALSE(variables.advance("i"));
  EXPECT_TRUE(variables.add_loop("i", 1, 1));  // defined again, as nested loops need
}

TEST(Variables, ExistingNameMakesIndexAndLoopDefinitionsNoOps) {
  Variables variables;
  variables.set_string("s", "text");
  EXPECT_FALSE(variables.add_index("s", {"a"}));
  EXPECT_FALSE(variables.add_loop("s", 1, 3));
  EXPECT_EQ(variables.find("s")->style, VariableStyle::string);
}

TEST(Variables, EqualAndStringReplaceEachOtherButNotIndexOrLoop) {
  Variables variables;
  variables.set_equal("x", "1+1");
  variables.set_string("x", "two");
  EXPECT_EQ(variables.find("x")->style, VariableStyle::string);
  variables.add_loop("i", 1, 2);
  EXPECT_THROW(variables.set_equal("i", "3"), Error);
  EXPECT_THROW(variables.set_string("i", "3"), Error);
}

TEST(Variables, NamesAreLettersDigitsAndUnderscores) {
  Variables variables;
  EXPECT_NO_THROW(variables.set_string("Abc_9", "x"));
  for (const char* bad : {"", "a-b", "a b", "a.b", "a$"}) {
    EXPECT_THROW(variables.set_string(bad, "x"), Error) << "'" << bad << "'";
  }
  EXPECT_THROW(variables.add_index("e", {}), Error);
  EXPECT_THROW(variables.advance("undefined"), Error);
}

class EvaluatorTest : public ::testing::Test {
protected:
  EvaluatorTest() : sim(log) { log.set_screen(false); }
  Evaluator evaluator(long max_references = 1000000) {
    return Evaluator(variables, sim, max_references);
  }
  polydem::Log log;
  polydem::Simulation sim;
  Variables variables;
};

TEST_F(EvaluatorTest, EqualVariablesReferToEachOther) {
  variables.set_equal("a", "2.5");
  variables.set_equal("b", "v_a*4");
  EXPECT_EQ(evaluator().variable_text("b"), "10");
  EXPECT_DOUBLE_EQ(evaluator().evaluate("v_b + 1"), 11.0);
}

TEST_F(EvaluatorTest, IndexLoopAndStringValuesAreNumbersInExpressions) {
  variables.add_index("p", {"200e3"});
  variables.add_loop("i", 3, 4);
  variables.set_string("s", "-1.5");
  EXPECT_DOUBLE_EQ(evaluator().evaluate("v_p + v_i + v_s"), 200001.5);
  EXPECT_EQ(evaluator().variable_text("p"), "200e3");
}

TEST_F(EvaluatorTest, UnknownBareNameIsAnErrorListingTheThermoKeywords) {
  try {
    evaluator().evaluate("xyz_not_a_keyword + 1");
    FAIL() << "no error";
  } catch (const Error& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("unknown name 'xyz_not_a_keyword' (available: ac, an, area, at, ", 0),
              0u)
        << message;
    EXPECT_NE(message.find("wyy) in expression 'xyz_not_a_keyword + 1'"), std::string::npos)
        << message;
  }
  try {
    evaluator().evaluate("ncontact/2");
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("; did you mean 'ncontacts'?)"), std::string::npos)
        << error.what();
  }
}

TEST_F(EvaluatorTest, CyclesAreNamed) {
  variables.set_equal("a", "v_b");
  variables.set_equal("b", "v_c + 1");
  variables.set_equal("c", "v_a");
  try {
    evaluator().variable_text("a");
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "variable 'a' refers to itself: a -> b -> c -> a");
  }
}

TEST_F(EvaluatorTest, LongChainsOfDistinctVariablesStopAtTheNestingLimit) {
  variables.set_equal("v0", "1");
  for (int i = 1; i <= 500; ++i) {
    variables.set_equal("v" + std::to_string(i), "v_v" + std::to_string(i - 1) + " + 1");
  }
  EXPECT_EQ(evaluator().variable_text("v99"), "100");
  EXPECT_THROW(evaluator().variable_text("v500"), Error);
}

TEST_F(EvaluatorTest, ExponentialFanOutStopsAtTheReferenceBudget) {
  variables.set_equal("x0", "1");
  for (int i = 1; i <= 60; ++i) {
    std::string previous = "v_x" + std::to_string(i - 1);
    variables.set_equal("x" + std::to_string(i), previous + " + " + previous);
  }
  EXPECT_EQ(evaluator().variable_text("x10"), "1024");
  try {
    evaluator(10000).variable_text("x60");  // 2^60 references without the budget
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("more than 10000 variable references"),
              std::string::npos);
  }
}

TEST(Variables, PaddedLoopsAreAsWideAsTheirLastValue) {
  Variables variables;
  variables.add_loop("i", 8, 10, true);
  EXPECT_EQ(current_text(*variables.find("i")), "08");
  variables.advance("i");
  variables.advance("i");
  EXPECT_EQ(current_text(*variables.find("i")), "10");
  variables.add_uloop("u", 100, 4, true);
  EXPECT_EQ(current_text(*variables.find("u")), "005");
  EXPECT_EQ(value_text(*variables.find("u"), 99), "100");
}

TEST(Variables, WorldAndUniverseListsStartAtTheirPosition) {
  Variables variables;
  ASSERT_TRUE(variables.add_list("w", VariableStyle::world, {"a", "b", "c"}, 2));
  EXPECT_EQ(current_text(*variables.find("w")), "c");
  ASSERT_TRUE(variables.add_list("u", VariableStyle::universe, {"200e3", "400e3"}, 1));
  EXPECT_EQ(current_text(*variables.find("u")), "400e3");
  EXPECT_EQ(value_count(*variables.find("u")), 2);
  EXPECT_FALSE(variables.add_list("u", VariableStyle::universe, {"x"}, 0));  // exists: no-op
  EXPECT_THROW(variables.add_list("v", VariableStyle::universe, {"x"}, 1), Error);
  EXPECT_THROW(variables.add_list("v", VariableStyle::world, {}, 0), Error);
}

TEST(Variables, MoveToSetsAUniverseOrUloopValueAndDeletesPastTheEnd) {
  Variables variables;
  variables.add_uloop("m", 3, 0, false);
  variables.add_list("p", VariableStyle::universe, {"a", "b", "c"}, 0);
  EXPECT_TRUE(variables.move_to("m", 2));
  EXPECT_TRUE(variables.move_to("p", 2));
  EXPECT_EQ(current_text(*variables.find("m")), "3");
  EXPECT_EQ(current_text(*variables.find("p")), "c");
  EXPECT_FALSE(variables.move_to("m", 3));
  EXPECT_EQ(variables.find("m"), nullptr);
  variables.add_index("i", {"x"});
  EXPECT_THROW(variables.move_to("i", 0), Error);
  EXPECT_THROW(variables.advance("p"), Error);  // universe values come from the handout
}

TEST(Variables, UloopValuesAreNumbersInExpressions) {
  polydem::Log log;
  log.set_screen(false);
  polydem::Simulation sim(log);
  Variables variables;
  variables.add_uloop("m", 12, 6, true);
  EXPECT_EQ(Evaluator(variables, sim, 0).evaluate("v_m * 2"), 14.0);
  EXPECT_EQ(Evaluator(variables, sim, 0).variable_text("m"), "07");
}

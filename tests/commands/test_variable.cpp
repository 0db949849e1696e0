// The variable command: the four styles and their LAMMPS redefinition rules.
#include "fixture.hpp"

TEST_F(DeckTest, EqualVariableIsEvaluatedWhenReferenced) {
  run(R"(variable a equal 2.5
variable b equal v_a*4
print "${b}"
variable a equal 3
print "${b}"
)");
  EXPECT_EQ(output(), "10\n12\n");
}

TEST_F(DeckTest, EqualFormulaMayBeSeveralWords) {
  run("variable a equal 1 + 2 * 3\nprint ${a}\n");
  EXPECT_EQ(output(), "7\n");
}

TEST_F(DeckTest, StringVariableKeepsItsTextAsWritten) {
  run("variable name string polydem\nvariable two string 200e3 and more\n"
      "print \"${name}|${two}\"\n");
  EXPECT_EQ(output(), "polydem|200e3 and more\n");
}

TEST_F(DeckTest, StringVariableIsReplacedWhenRedefined) {
  run("variable s string one\nvariable s string two\nprint ${s}\n");
  EXPECT_EQ(output(), "two\n");
}

TEST_F(DeckTest, IndexVariableGivesTheWordAsWrittenNotTheNumber) {
  run("variable p index 200e3 400e3\nprint \"p=${p} $(v_p)\"\n");
  EXPECT_EQ(output(), "p=200e3 200000\n");
}

TEST_F(DeckTest, RedefiningAnIndexVariableIsIgnored) {
  run("variable p index 1 2\nvariable p index 7 8\nprint ${p}\n");
  EXPECT_EQ(output(), "1\n");
}

TEST_F(DeckTest, CommandLineIndexValueWinsOverTheDecksOwn) {
  ASSERT_TRUE(interpreter().variables().add_index("pc", {"400e3"}));
  run("variable pc index 200e3\nprint ${pc}\n");
  EXPECT_EQ(output(), "400e3\n");
}

TEST_F(DeckTest, LoopVariableCountsFromOneOrFromN1) {
  run("variable i loop 3\nvariable j loop 5 6\nprint \"${i} ${j} $(v_i + v_j)\"\n");
  EXPECT_EQ(output(), "1 5 6\n");
}

TEST_F(DeckTest, DeletedVariableIsUndefined) {
  run("variable a equal 1\nvariable a delete\nvariable never delete\n");
  expect_error("print ${a}\n", R"(test\.in:1: print: undefined variable 'a')");
}

TEST_F(DeckTest, IndexVariableCannotBecomeEqual) {
  expect_error("variable p index 1\nvariable p equal 2\n",
               R"(test\.in:2: variable: variable 'p' exists as index style and cannot be )"
               R"(redefined as equal)");
}

TEST_F(DeckTest, VariableReferringToItselfIsAnErrorNamingTheCycle) {
  expect_error("variable a equal v_a+1\nprint ${a}\n",
               R"(test\.in:2: print: variable 'a' refers to itself: a -> a)");
  expect_error("variable x equal v_y\nvariable y equal 2*v_x\nprint $(v_x)\n",
               R"(variable 'x' refers to itself: x -> y -> x)");
}

TEST_F(DeckTest, NonNumericStringInAnExpressionIsAnError) {
  expect_error("variable s string abc\nprint $(v_s+1)\n", R"(variable 's' is 'abc', not a number)");
}

TEST_F(DeckTest, VariableCommandRejectsBadWords) {
  expect_error("variable a\n", R"(test\.in:1: variable: expected 2 arguments: variable NAME)");
  expect_error("variable a equal\n", R"(expected 3 arguments)");
  expect_error("variable a fancy 1\n", R"(unknown variable style 'fancy')");
  expect_error("variable a-b equal 1\n", R"(invalid variable name 'a-b')");
  expect_error("variable i loop 0\n", R"(loop variable 'i' needs N >= 1)");
  expect_error("variable i loop 5 2\n", R"(the first value must not exceed the last)");
  expect_error("variable i loop 2.5\n", R"(expected an integer for 'N', got '2.5')");
  expect_error("variable i loop 1 2 3\n", R"(unexpected argument '3')");
}

// ---- the styles of partitioned runs (world, universe, uloop) ----

namespace {

// Makes the test's interpreter partition `partition` of `partitions`, handing values out through
// a file in the test's directory; returns the lines it reports to the universe log.
std::shared_ptr<std::vector<std::string>> make_partition(polydem::script::Interpreter& interpreter,
                                                         const std::string& handout, int partitions,
                                                         int partition) {
  auto lines = std::make_shared<std::vector<std::string>>();
  interpreter.set_universe(std::make_shared<polydem::script::Universe>(
      partitions, partition, handout, "run-1",
      [lines](const std::string& line) { lines->push_back(line); }));
  return lines;
}

}  // namespace

TEST_F(DeckTest, WithOnePartitionUloopCountsLikeLoopAndUniverseStepsLikeIndex) {
  run(R"(variable m uloop 3
variable p universe 200e3 400e3 800e3
label member
print "member ${m} at ${p}"
next m p
jump SELF member
print "after the sweep"
)");
  EXPECT_EQ(output(), "member 1 at 200e3\nmember 2 at 400e3\nmember 3 at 800e3\nafter the sweep\n");
  EXPECT_EQ(interpreter().variables().find("m"), nullptr);
}

TEST_F(DeckTest, WithOnePartitionAWorldVariableHasOneValue) {
  run("variable part world 0\nprint \"partition ${part}\"\n");
  EXPECT_EQ(output(), "partition 0\n");
  expect_error("variable two world a b\n",
               R"(world variable 'two' has 2 values for 1 partitions: it needs exactly one)");
}

TEST_F(DeckTest, UloopAndLoopPadTheirValuesWithZeros) {
  run("variable m uloop 12 pad\nvariable i loop 9 10 pad\nprint \"m${m} i${i} $(v_m+v_i)\"\n");
  EXPECT_EQ(output(), "m01 i09 10\n");
}

TEST_F(DeckTest, DefiningAnExistingUloopOrUniverseVariableIsIgnored) {
  run("variable m uloop 3\nnext m\nvariable m uloop 3\nprint ${m}\nvariable m delete\n"
      "variable p universe a b\nvariable p universe c d\nprint ${p}\n");
  EXPECT_EQ(output(), "2\na\n");
}

TEST_F(DeckTest, UloopAndUniverseRejectBadWords) {
  expect_error("variable m uloop\n", R"(expected 3 arguments)");
  expect_error("variable m uloop 0\n", R"(uloop variable 'm' needs N >= 1, got 0)");
  expect_error("variable m uloop 4 5\n", R"(unexpected argument '5')");
  expect_error("variable m uloop four\n", R"(expected an integer for 'N', got 'four')");
  expect_error("variable m uloop 4\nvariable p universe a b\n",
               R"(universe variable 'p' has 2 values but 'm' has 4: universe and uloop)");
  expect_error("variable w world\n", R"(expected 3 arguments)");
}

TEST_F(DeckTest, PartitionsStartWithTheirOwnValueAndTakeTheNextFreeOne) {
  std::string handout = write_file("tmp.polydem.variable", "");
  auto lines = make_partition(interpreter(), handout, 2, 1);
  run(R"(variable part world a b
variable m uloop 5
print "${part}: ${m}"
next m
print "${part}: ${m}"
next m
print "${part}: ${m}"
)");
  // Partition 1 starts with value 2; values 3 and 4 follow, no other partition having asked.
  EXPECT_EQ(output(), "b: 2\nb: 3\nb: 4\n");
  ASSERT_EQ(lines->size(), 3u);
  EXPECT_EQ((*lines)[0], "Initial value 2 of 5 on partition 1 (m = 2)");
  EXPECT_EQ((*lines)[1], "Increment via next: value 3 of 5 on partition 1 (m = 3)");
}

TEST_F(DeckTest, PartitionedSweepsNeedAValuePerPartition) {
  std::string handout = write_file("tmp.polydem.variable", "");
  make_partition(interpreter(), handout, 3, 0);
  expect_error("variable m uloop 2\n",
               R"(uloop variable 'm' has 2 values for 3 partitions: it needs at least one value)");
  expect_error("variable p universe a b\n", R"(universe variable 'p' has 2 values for 3)");
  expect_error("variable w world a b\n", R"(world variable 'w' has 2 values for 3 partitions)");
}

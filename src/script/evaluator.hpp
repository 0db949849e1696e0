#pragma once
// Gives expressions and substitutions their meaning: v_NAME and ${NAME} are the deck's
// variables, a bare name is a thermo keyword of the simulation (analysis/thermo.hpp).
//
// Equal-style variables are evaluated when referenced, so they can refer to one another. Two
// guards keep any deck finite: a variable that refers to itself (directly or through others) is
// an error naming the cycle, and one top-level evaluation may resolve at most `max_references`
// variable references (b = v_a+v_a, c = v_b+v_b, ... doubles the work at each level). A chain
// of distinct variables deeper than kMaxVariableNesting is an error too (it would exhaust the
// stack long before any real deck needs it).
// An Evaluator is cheap and is made for each use; it holds no state between evaluations.
#include <string>
#include <vector>

#include "script/expression.hpp"
#include "script/substitution.hpp"
#include "script/variables.hpp"

namespace polydem {
class Simulation;
}

namespace polydem::script {

constexpr std::size_t kMaxVariableNesting = 100;

class Evaluator final : public ExpressionContext, public SubstitutionSource {
public:
  Evaluator(const Variables& variables, const Simulation& sim, long max_references);

  // The value of an expression ("v_a*4", "step > 100").
  double evaluate(const std::string& expression);

  // SubstitutionSource: ${NAME} and $(EXPRESSION).
  std::string variable_text(const std::string& name) override;
  std::string immediate_text(const std::string& expression) override;

  // ExpressionContext: v_NAME and bare names.
  double variable_value(const std::string& name) override;
  bool name_value(const std::string& name, double& value) override;
  // The thermo keywords, and the closest to `name`.
  std::string unknown_name_hint(const std::string& name) override;

private:
  const Variable& find(const std::string& name) const;
  double evaluate_formula(const std::string& name, const Variable& variable);
  void count_reference(const std::string& name);

  const Variables& variables_;
  const Simulation& sim_;
  long max_references_;
  long references_ = 0;
  std::vector<std::string> evaluating_;  // equal-style variables being evaluated, outermost first
};

}  // namespace polydem::script

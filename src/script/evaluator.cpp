#include "script/evaluator.hpp"

#include <algorithm>

#include "analysis/thermo.hpp"
#include "script/numbers.hpp"
#include "util/error.hpp"
#include "util/suggest.hpp"

namespace polydem::script {

Evaluator::Evaluator(const Variables& variables, const Simulation& sim, long max_references)
    : variables_(variables), sim_(sim), max_references_(max_references) {}

double Evaluator::evaluate(const std::string& expression) {
  return evaluate_expression(expression, *this);
}

std::string Evaluator::immediate_text(const std::string& expression) {
  return format_number(evaluate(expression));
}

const Variable& Evaluator::find(const std::string& name) const {
  const Variable* variable = variables_.find(name);
  if (variable == nullptr) throw Error("undefined variable '" + name + "'");
  return *variable;
}

void Evaluator::count_reference(const std::string& name) {
  if (max_references_ > 0 && ++references_ > max_references_) {
    throw Error("more than " + std::to_string(max_references_) +
                " variable references in one evaluation (at '" + name + "')");
  }
}

std::string Evaluator::variable_text(const std::string& name) {
  count_reference(name);
  const Variable& variable = find(name);
  if (variable.style != VariableStyle::equal) return current_text(variable);
  return format_number(evaluate_formula(name, variable));
}

double Evaluator::variable_value(const std::string& name) {
  count_reference(name);
  const Variable& variable = find(name);
  if (variable.style == VariableStyle::equal) return evaluate_formula(name, variable);
  if (variable.style == VariableStyle::loop || variable.style == VariableStyle::uloop) {
    return static_cast<double>(variable.loop_current);
  }
  std::string text = current_text(variable);
  std::optional<double> value = read_number(text);
  if (!value) {
    throw Error("variable '" + name + "' is '" + text + "', not a number, in an expression");
  }
  return *value;
}

double Evaluator::evaluate_formula(const std::string& name, const Variable& variable) {
  if (std::find(evaluating_.begin(), evaluating_.end(), name) != evaluating_.end()) {
    std::string cycle;
    for (const std::string& outer : evaluating_) cycle += outer + " -> ";
    throw Error("variable '" + name + "' refers to itself: " + cycle + name);
  }
  if (evaluating_.size() >= kMaxVariableNesting) {
    throw Error("equal-style variables nested more than " + std::to_string(kMaxVariableNesting) +
                " deep (at '" + name + "')");
  }
  // Copy the formula: nothing may change the variables during an evaluation, but the Variable
  // must not be read through a reference while nested evaluations run.
  std::string formula = variable.words.at(0);
  evaluating_.push_back(name);
  try {
    double value = evaluate_expression(formula, *this);
    evaluating_.pop_back();
    return value;
  } catch (...) {
    evaluating_.pop_back();
    throw;
  }
}

bool Evaluator::name_value(const std::string& name, double& value) {
  return thermo_value(sim_, name, value);
}

std::string Evaluator::unknown_name_hint(const std::string& name) {
  return available_words(name, thermo_keywords());
}

}  // namespace polydem::script

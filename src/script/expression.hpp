#pragma once
// Arithmetic expressions of equal-style variables, $(...) and if conditions.
//
// Grammar, loosest binding first (all binary operators are left-associative except '^'):
//   ||        logical or          (1 or 0; both sides are always evaluated)
//   &&        logical and
//   == !=     equality
//   < <= > >= comparison
//   + -       sum
//   * /       product
//   - + !     unary minus, plus, not
//   ^         power, right-associative and tighter than unary minus: -2^2 = -4, 2^3^2 = 512
//   primary   number (200e3, .5), (EXPR), FUNCTION(ARGS), is_file(PATH), v_NAME, NAME
// Unlike LAMMPS, unary minus binds looser than '^' (the usual mathematical convention).
// Functions: sqrt exp ln (natural) log (base 10) abs sin cos tan (radians) atan2(y,x) floor ceil
// and min/max of two or more arguments. v_NAME is a variable; a bare NAME is a thermo keyword.
// is_file(PATH) is 1 when PATH (taken as written, up to the ')'; quote it for blanks or
// parentheses) is a readable regular file, else 0, as LAMMPS's is_file().
//
// Strings, as in LAMMPS's if: the two sides of == and != may both be strings, compared as text:
// 'quoted text', or a bare word of letters, digits and underscores that is no thermo keyword
// (`${mode} == drained` after substitution). A string compared with a number is an error;
// strings have no other operator.
//
// Errors are polydem::Error: "division by zero in expression 'v_a/0'", "sqrt of a negative
// number", "unbalanced parentheses", "unknown function 'foo'", "unexpected 'x'" (trailing or
// misplaced text), "empty expression", and any non-finite intermediate result (overflow, NaN).
// Nesting deeper than kMaxExpressionDepth is an error too, so no input can overflow the stack.
#include <string>

namespace polydem::script {

constexpr int kMaxExpressionDepth = 200;

// What the names in an expression mean; the interpreter's Evaluator implements it.
class ExpressionContext {
public:
  virtual ~ExpressionContext() = default;
  // The value of v_NAME; throws polydem::Error (already explained) when it has none.
  virtual double variable_value(const std::string& name) = 0;
  // Sets `value` and returns true for a known bare name; false makes the expression report
  // "unknown name 'NAME'" followed by unknown_name_hint(NAME).
  virtual bool name_value(const std::string& name, double& value) = 0;
  // is_file(PATH): whether PATH is a readable regular file (relative to the working directory).
  virtual bool is_file(const std::string& path);
  // What the error of an unknown name adds: the known names, the closest. Empty by default.
  virtual std::string unknown_name_hint(const std::string& /*name*/) { return ""; }
};

// Errors found in the expression itself carry "... in expression 'TEXT'"; errors from the
// context (a variable's own formula, a thermo keyword) pass through unchanged.
double evaluate_expression(const std::string& text, ExpressionContext& context);

}  // namespace polydem::script

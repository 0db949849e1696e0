#pragma once
// The deck's variables, with LAMMPS semantics:
//   equal   a formula, evaluated each time it is referenced (so it follows what it refers to)
//   string  a text
//   index   a list of words; `next` steps through them
//   loop    the integers first..last; `next` steps through them
// Redefining an equal or string variable replaces it; defining an index or loop variable that
// already exists (of any style) does nothing, so that `-var pc 400e3` on the command line wins
// over the deck's `variable pc index 200e3`. Changing the style of an existing variable to equal
// or string is an error rather than a silent surprise.
#include <map>
#include <string>
#include <vector>

namespace polydem::script {

enum class VariableStyle { equal, string, index, loop };

struct Variable {
  VariableStyle style = VariableStyle::string;
  std::vector<std::string> words;  // equal: {formula}; string: {text}; index: every value
  std::size_t position = 0;        // index: the current value
  long loop_current = 0;           // loop: the current value, and the last one
  long loop_last = 0;
};

const char* style_name(VariableStyle style);

// The current text of a string, index or loop variable (equal needs an evaluator).
std::string current_text(const Variable& variable);

// Letters, digits and underscores.
bool is_valid_variable_name(const std::string& name);

class Variables {
public:
  // Throw polydem::Error for an invalid name or an existing index/loop variable of that name.
  void set_equal(const std::string& name, const std::string& formula);
  void set_string(const std::string& name, const std::string& text);
  // Return false (and change nothing) when the name exists already. Throw polydem::Error for an
  // invalid name, an empty list, or first > last.
  bool add_index(const std::string& name, const std::vector<std::string>& values);
  bool add_loop(const std::string& name, long first, long last);

  // Moves an index or loop variable to its next value. Returns false when it had none left: the
  // variable is then deleted, so that a loop can be defined again (nested loops). Throws
  // polydem::Error for an undefined variable or another style.
  bool advance(const std::string& name);

  void remove(const std::string& name);  // nothing happens if it does not exist
  void clear() { variables_.clear(); }
  const Variable* find(const std::string& name) const;
  std::vector<std::string> names() const;

private:
  void set_replaceable(const std::string& name, Variable variable);
  std::map<std::string, Variable> variables_;
};

}  // namespace polydem::script

#pragma once
// The deck's variables, with LAMMPS semantics:
//   equal   a formula, evaluated each time it is referenced (so it follows what it refers to)
//   string  a text
//   index   a list of words; `next` steps through them
//   loop    the integers first..last; `next` steps through them
//   world   one word per partition of a -partition run; each partition sees its own
//   universe a list of words handed out to the partitions (script/sweep_variables.hpp)
//   uloop   the integers 1..N handed out the same way
// Redefining an equal or string variable replaces it; defining an index, loop, world, universe
// or uloop variable that already exists (of any style) does nothing, so that `-var pc 400e3` on the
// command line wins over the deck's `variable pc index 200e3`. Changing the style of an existing
// variable to equal or string is an error rather than a silent surprise.
#include <map>
#include <string>
#include <vector>

namespace polydem::script {

enum class VariableStyle { equal, string, index, loop, world, universe, uloop };

struct Variable {
  VariableStyle style = VariableStyle::string;
  std::vector<std::string> words;  // equal: {formula}; string: {text}; index, world, universe:
                                   // every value
  std::size_t position = 0;        // index, world, universe: the current value
  long loop_current = 0;           // loop, uloop: the current value, and the last one
  long loop_last = 0;
  int pad = 0;  // loop, uloop: digits of the text with leading zeros (`pad`); 0: none
};

const char* style_name(VariableStyle style);

// The current text of a variable other than equal (which needs an evaluator). A padded loop
// value has as many digits as the last value: 01 02 ... 10.
std::string current_text(const Variable& variable);

// The text of value `index` (0-based) of a universe or uloop variable, current or not.
std::string value_text(const Variable& variable, long index);

// How many values a universe or uloop variable has.
long value_count(const Variable& variable);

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
  bool add_loop(const std::string& name, long first, long last, bool pad = false);
  // A world or universe variable (a list of words) at value `position`, a uloop one (1..count)
  // at value `position` + 1. Return false when the name exists; throw for an invalid name, an
  // empty list or a position past the end. The partition rules are in sweep_variables.hpp.
  bool add_list(const std::string& name, VariableStyle style,
                const std::vector<std::string>& values, std::size_t position);
  bool add_uloop(const std::string& name, long count, long position, bool pad);

  // Moves an index or loop variable to its next value. Returns false when it had none left: the
  // variable is then deleted, so that a loop can be defined again (nested loops). Throws
  // polydem::Error for an undefined variable or another style.
  bool advance(const std::string& name);
  // Moves a universe or uloop variable to value `index` (0-based); past its last value it is
  // deleted and the result is false.
  bool move_to(const std::string& name, long index);

  void remove(const std::string& name);  // nothing happens if it does not exist
  void clear() { variables_.clear(); }
  const Variable* find(const std::string& name) const;
  std::vector<std::string> names() const;

private:
  void set_replaceable(const std::string& name, Variable variable);
  std::map<std::string, Variable> variables_;
};

}  // namespace polydem::script

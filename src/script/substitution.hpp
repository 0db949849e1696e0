#pragma once
// Substitution of ${NAME} (the text of a variable) and $(EXPR) (an expression evaluated now and
// printed with format_number) into a line, as LAMMPS does. There is no one-letter $x form: a '$'
// that starts neither is an error, so a typo cannot silently stay in a command.
//
// A deck line is substituted outside quotes only (Quotes::respect): the text inside quotes
// reaches the command as written, and commands such as print and if substitute it when they run
// (Quotes::ignore), so that the value is the one current at that moment. The substituted text
// is not scanned again, so a value containing "${x}" cannot recurse.
#include <string>

namespace polydem::script {

// Where substituted values come from (the interpreter's variables and evaluator).
class SubstitutionSource {
public:
  virtual ~SubstitutionSource() = default;
  // The text of ${name}; throws polydem::Error for an undefined variable.
  virtual std::string variable_text(const std::string& name) = 0;
  // The text of $(expression); throws polydem::Error when it cannot be evaluated.
  virtual std::string immediate_text(const std::string& expression) = 0;
};

enum class Quotes { respect, ignore };

// Throws polydem::Error as soon as the result grows beyond `max_length` characters, so that a
// runaway deck (a string doubling itself in a loop) fails cleanly instead of exhausting memory.
std::string substitute(const std::string& text, SubstitutionSource& source, Quotes quotes,
                       std::size_t max_length = std::string::npos);

}  // namespace polydem::script

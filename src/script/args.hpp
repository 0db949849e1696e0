#pragma once
// The one shared parser of command words, so that every command reports a missing value, a
// wrong type, an unknown keyword and a duplicated keyword in the same words:
//   expected a number for 'strain', got 'abc'
//   keyword 'rate' needs 1 value
//   unknown keyword 'strian'
//   keyword 'rate' given twice
// Errors are polydem::Error; the interpreter adds file, line and command name.
#include <cstddef>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "script/registry.hpp"

namespace polydem::script {

// Conversions of one word; `what` names the argument in the error message.
double parse_number(const std::string& word, const std::string& what);
long parse_integer(const std::string& word, const std::string& what);

// Throws "expected N arguments: USAGE" style errors when args.size() < count.
void require_args(const Args& args, std::size_t count, const std::string& usage);

// Throws "unexpected argument 'WORD' (at most N arguments): USAGE" when args.size() > count.
void require_at_most_args(const Args& args, std::size_t count, const std::string& usage);

// "yes" or "no"; anything else throws "expected yes or no for 'WHAT', got 'WORD'".
bool parse_yes_no(const std::string& word, const std::string& what);

struct KeywordSpec {
  std::string name;
  // Number of values after the keyword; kVariadic takes every following word up to the next
  // keyword of the spec (at least one).
  int values = 1;
};
constexpr int kVariadic = -1;

// Keyword/value pairs from args[from] on.
class Keywords {
public:
  Keywords(const Args& args, std::size_t from, std::initializer_list<KeywordSpec> spec);

  bool has(const std::string& name) const;
  const std::vector<std::string>& values(const std::string& name) const;  // throws if absent
  std::string word(const std::string& name, const std::string& fallback) const;
  double number(const std::string& name, double fallback) const;
  long integer(const std::string& name, long fallback) const;

private:
  std::map<std::string, std::vector<std::string>> found_;
};

}  // namespace polydem::script

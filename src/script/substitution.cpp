#include "script/substitution.hpp"

#include "script/lexer.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

// Position of the ')' that closes the '(' at `open`, or npos.
std::size_t matching_parenthesis(const std::string& text, std::size_t open) {
  int depth = 0;
  for (std::size_t pos = open; pos < text.size(); ++pos) {
    if (text[pos] == '(') ++depth;
    if (text[pos] == ')' && --depth == 0) return pos;
  }
  return std::string::npos;
}

// Appends the value of the reference that starts with the '$' at `dollar`; returns the position
// just after the reference.
std::size_t append_reference(const std::string& text, std::size_t dollar,
                             SubstitutionSource& source, std::string& out) {
  char kind = dollar + 1 < text.size() ? text[dollar + 1] : '\0';
  if (kind == '{') {
    std::size_t close = text.find('}', dollar + 2);
    if (close == std::string::npos) throw Error("missing '}' after '${'");
    std::string name = text.substr(dollar + 2, close - dollar - 2);
    if (name.empty()) throw Error("empty variable name in '${}'");
    out += source.variable_text(name);
    return close + 1;
  }
  if (kind == '(') {
    std::size_t close = matching_parenthesis(text, dollar + 1);
    if (close == std::string::npos) throw Error("missing ')' after '$('");
    out += source.immediate_text(text.substr(dollar + 2, close - dollar - 2));
    return close + 1;
  }
  throw Error("'$' must start ${NAME} or $(EXPRESSION); found '" + text.substr(dollar, 2) + "'");
}

}  // namespace

std::string substitute(const std::string& text, SubstitutionSource& source, Quotes quotes,
                       std::size_t max_length) {
  if (text.find('$') == std::string::npos) return text;
  std::string out;
  out.reserve(text.size());
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t quote = quotes == Quotes::respect ? quote_opening(text, pos) : 0;
    if (quote > 0) {
      std::size_t end = quote_closing(text, pos, quote);
      out.append(text, pos, end - pos);
      pos = end;
    } else if (text[pos] == '$') {
      pos = append_reference(text, pos, source, out);
    } else {
      // Copy the plain run up to the next character that may start a reference or a quote.
      std::size_t next = text.find_first_of(quotes == Quotes::respect ? "$'\"" : "$", pos + 1);
      if (next == std::string::npos) next = text.size();
      out.append(text, pos, next - pos);
      pos = next;
    }
    if (out.size() > max_length) {
      throw Error("line longer than " + std::to_string(max_length) +
                  " characters after substitution");
    }
  }
  return out;
}

}  // namespace polydem::script

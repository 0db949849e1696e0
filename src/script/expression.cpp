#include "script/expression.hpp"

#include <unistd.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "script/numbers.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

// An error in the expression's own text or arithmetic. It is caught in evaluate_expression,
// which adds the expression text; errors of the context are polydem::Error and pass through.
struct ExpressionError {
  std::string message;
};

[[noreturn]] void fail(const std::string& message) { throw ExpressionError{message}; }

double finite(double value, const std::string& operation) {
  if (!std::isfinite(value)) fail("the result of " + operation + " is not a finite number");
  return value;
}

enum class Arity { exact, at_least };

void require_arguments(const std::string& name, const std::vector<double>& args, std::size_t count,
                       Arity arity) {
  if (args.size() == count || (arity == Arity::at_least && args.size() > count)) return;
  std::string expected = (arity == Arity::at_least ? "at least " : "") + std::to_string(count);
  fail(name + "() takes " + expected + " argument" + (count == 1 ? "" : "s") + ", got " +
       std::to_string(args.size()));
}

bool is_function(const std::string& name) {
  static const char* const kFunctions[] = {"sqrt", "exp",   "ln",    "log",  "abs", "sin", "cos",
                                           "tan",  "atan2", "floor", "ceil", "min", "max"};
  for (const char* function : kFunctions) {
    if (name == function) return true;
  }
  return false;
}

double apply_one_argument(const std::string& name, double x) {
  if (name == "sqrt") {
    if (x < 0) fail("sqrt of a negative number (" + format_number(x) + ")");
    return std::sqrt(x);
  }
  if (name == "ln" || name == "log") {
    if (x <= 0) fail(name + " of a non-positive number (" + format_number(x) + ")");
    return name == "ln" ? std::log(x) : std::log10(x);
  }
  if (name == "exp") return std::exp(x);
  if (name == "abs") return std::fabs(x);
  if (name == "sin") return std::sin(x);
  if (name == "cos") return std::cos(x);
  if (name == "tan") return std::tan(x);
  if (name == "floor") return std::floor(x);
  return std::ceil(x);
}

double apply_function(const std::string& name, const std::vector<double>& args) {
  if (name == "min" || name == "max") {
    require_arguments(name, args, 2, Arity::at_least);
    double result = args[0];
    for (double arg : args)
      result = name == "min" ? std::fmin(result, arg) : std::fmax(result, arg);
    return result;
  }
  if (name == "atan2") {
    require_arguments(name, args, 2, Arity::exact);
    return std::atan2(args[0], args[1]);
  }
  require_arguments(name, args, 1, Arity::exact);
  return finite(apply_one_argument(name, args[0]), name + "()");
}

bool is_quote(char c) { return c == '\'' || c == '"'; }

bool is_word_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// A string operand of == or != (see expression.hpp), and whether it was quoted.
struct StringOperand {
  std::string text;
  bool quoted = false;
};

// What to say about a string where a number is needed: a bare word is most likely a misspelt
// thermo keyword.
std::string string_with_number_message(const StringOperand& operand) {
  if (operand.quoted) {
    return "cannot compare the string '" + operand.text + "' with a number";
  }
  return "unknown name '" + operand.text +
         "' (as a string it can only be compared with another string)";
}

// Recursive descent over the text; one method per precedence level, evaluating as it parses
// (expressions are short and equal-style variables are re-read at every use anyway).
class Parser {
public:
  Parser(const std::string& text, ExpressionContext& context) : text_(text), context_(context) {}

  double parse_all() {
    skip_blanks();
    if (pos_ == text_.size()) fail("empty expression");
    double value = parse_or();
    skip_blanks();
    if (pos_ < text_.size()) {
      if (text_[pos_] == ')') fail("unbalanced parentheses: unexpected ')'");
      std::string hint = text_[pos_] == '=' ? " (use '==' to compare)" : "";
      fail("unexpected '" + text_.substr(pos_, 20) + "'" + hint);
    }
    return value;
  }

private:
  // Counts nesting, so that "((((...", "----..." or "2^2^2^..." cannot overflow the stack.
  class DepthGuard {
  public:
    explicit DepthGuard(int& depth) : depth_(depth) {
      if (++depth_ > kMaxExpressionDepth) fail("expression nested too deeply");
    }
    ~DepthGuard() { --depth_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;

  private:
    int& depth_;
  };

  void skip_blanks() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }

  // Consumes `op` if the text continues with it (after blanks), but not when it is only the
  // start of a longer operator given in `not_followed_by` ("<" is not the start of "<=").
  bool accept(std::string_view op, char not_followed_by = '\0') {
    skip_blanks();
    if (text_.compare(pos_, op.size(), op) != 0) return false;
    std::size_t next = pos_ + op.size();
    if (not_followed_by != '\0' && next < text_.size() && text_[next] == not_followed_by) {
      return false;
    }
    pos_ = next;
    return true;
  }

  double parse_or() {
    double value = parse_and();
    while (accept("||")) {
      double right = parse_and();
      value = (value != 0.0 || right != 0.0) ? 1.0 : 0.0;
    }
    return value;
  }

  double parse_and() {
    double value = parse_equality();
    while (accept("&&")) {
      double right = parse_equality();
      value = (value != 0.0 && right != 0.0) ? 1.0 : 0.0;
    }
    return value;
  }

  double parse_equality() {
    double value = 0.0;
    if (!parse_string_comparison(value)) value = parse_comparison();
    while (true) {
      bool equal = accept("==");
      if (!equal && !accept("!=")) return value;
      if (std::optional<StringOperand> text = parse_string_operand()) {
        fail(string_with_number_message(*text));
      }
      value = (value == parse_comparison()) == equal ? 1.0 : 0.0;
    }
  }

  // STRING == STRING or STRING != STRING. Returns false, with the position unchanged, when the
  // text does not start with a string followed by == or != (a lone word is then an unknown
  // name of the numeric grammar).
  bool parse_string_comparison(double& value) {
    std::size_t start = pos_;
    std::optional<StringOperand> left = parse_string_operand();
    if (!left) return false;
    bool equal = accept("==");
    if (!equal && !accept("!=")) {
      pos_ = start;
      return false;
    }
    std::optional<StringOperand> right = parse_string_operand();
    if (!right) fail(string_with_number_message(*left));
    value = (left->text == right->text) == equal ? 1.0 : 0.0;
    return true;
  }

  // 'text' or "text", or a bare word that stands alone (only ==, !=, &&, ||, ')' or the end
  // after it) and is neither a variable v_NAME, a function nor a thermo keyword. Leaves the
  // position unchanged when there is none.
  std::optional<StringOperand> parse_string_operand() {
    skip_blanks();
    if (pos_ < text_.size() && is_quote(text_[pos_])) return StringOperand{parse_quoted(), true};
    if (pos_ == text_.size() || !is_word_start(text_[pos_])) return std::nullopt;
    std::size_t start = pos_;
    while (pos_ < text_.size() && is_word_char(text_[pos_])) ++pos_;
    std::string word = text_.substr(start, pos_ - start);
    std::size_t end = pos_;
    skip_blanks();
    bool alone = pos_ == text_.size();
    for (const char* follower : {"==", "!=", "&&", "||", ")"}) {
      alone = alone || text_.compare(pos_, std::string_view(follower).size(), follower) == 0;
    }
    double ignored = 0.0;
    if (!alone || (word.size() > 2 && word.compare(0, 2, "v_") == 0) ||
        context_.name_value(word, ignored)) {
      pos_ = start;
      return std::nullopt;
    }
    pos_ = end;
    return StringOperand{word};
  }

  // The text between a quote and the next one of the same kind.
  std::string parse_quoted() {
    char quote = text_[pos_];
    std::size_t close = text_.find(quote, pos_ + 1);
    if (close == std::string::npos) fail(std::string("unterminated string: missing ") + quote);
    std::string text = text_.substr(pos_ + 1, close - pos_ - 1);
    pos_ = close + 1;
    return text;
  }

  double parse_comparison() {
    double value = parse_sum();
    while (true) {
      if (accept("<=")) {
        value = value <= parse_sum() ? 1.0 : 0.0;
      } else if (accept(">=")) {
        value = value >= parse_sum() ? 1.0 : 0.0;
      } else if (accept("<")) {
        value = value < parse_sum() ? 1.0 : 0.0;
      } else if (accept(">")) {
        value = value > parse_sum() ? 1.0 : 0.0;
      } else {
        return value;
      }
    }
  }

  double parse_sum() {
    double value = parse_product();
    while (true) {
      if (accept("+")) {
        value = finite(value + parse_product(), "'+'");
      } else if (accept("-")) {
        value = finite(value - parse_product(), "'-'");
      } else {
        return value;
      }
    }
  }

  double parse_product() {
    double value = parse_unary();
    while (true) {
      if (accept("*")) {
        value = finite(value * parse_unary(), "'*'");
      } else if (accept("/")) {
        double divisor = parse_unary();
        if (divisor == 0.0) fail("division by zero");
        value = finite(value / divisor, "'/'");
      } else {
        return value;
      }
    }
  }

  double parse_unary() {
    DepthGuard guard(depth_);
    if (accept("-")) return -parse_unary();
    if (accept("+")) return parse_unary();
    if (accept("!", '=')) return parse_unary() == 0.0 ? 1.0 : 0.0;
    return parse_power();
  }

  double parse_power() {
    double base = parse_primary();
    if (!accept("^")) return base;
    double exponent = parse_unary();  // right-associative; allows 2^-1
    return finite(std::pow(base, exponent), "'^'");
  }

  double parse_primary() {
    skip_blanks();
    if (pos_ == text_.size()) fail("expected a value at the end of the expression");
    char c = text_[pos_];
    if (c == '(') {
      ++pos_;
      double value = parse_or();
      if (!accept(")")) fail("unbalanced parentheses: missing ')'");
      return value;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return parse_number();
    if (is_word_start(c)) return parse_name();
    if (is_quote(c)) {
      fail("the string '" + parse_quoted() + "' is not a number: strings can only be compared" +
           " with == or != to another string");
    }
    fail("expected a value, found '" + text_.substr(pos_, 20) + "'");
  }

  double parse_number() {
    std::size_t length = number_literal_length(std::string_view(text_).substr(pos_));
    if (length == 0) fail("malformed number '" + text_.substr(pos_, 20) + "'");
    double value = 0.0;
    auto result = std::from_chars(text_.data() + pos_, text_.data() + pos_ + length, value);
    if (result.ec != std::errc() || !std::isfinite(value)) {
      fail("number out of range '" + text_.substr(pos_, length) + "'");
    }
    pos_ += length;
    return value;
  }

  double parse_name() {
    std::size_t start = pos_;
    while (pos_ < text_.size() &&
           (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) {
      ++pos_;
    }
    std::string name = text_.substr(start, pos_ - start);
    if (name == "is_file" && accept("(")) return parse_is_file();
    if (accept("(")) return parse_call(name);
    if (name.size() > 2 && name.compare(0, 2, "v_") == 0) {
      return context_.variable_value(name.substr(2));
    }
    double value = 0.0;
    if (!context_.name_value(name, value))
      fail("unknown name '" + name + "'" + context_.unknown_name_hint(name));
    return value;
  }

  // is_file(PATH): PATH as written up to the ')' (blanks around it dropped), or quoted.
  double parse_is_file() {
    skip_blanks();
    std::string path;
    if (pos_ < text_.size() && is_quote(text_[pos_])) {
      path = parse_quoted();
    } else {
      std::size_t close = text_.find(')', pos_);
      if (close == std::string::npos) fail("unbalanced parentheses: missing ')' after is_file(");
      path = text_.substr(pos_, close - pos_);
      path.erase(path.find_last_not_of(" \t") + 1);
      pos_ = close;
    }
    if (!accept(")")) fail("unbalanced parentheses: missing ')' after the file name of is_file");
    if (path.empty()) fail("is_file() needs a file name");
    return context_.is_file(path) ? 1.0 : 0.0;
  }

  double parse_call(const std::string& name) {
    if (!is_function(name)) fail("unknown function '" + name + "'");
    std::vector<double> args;
    if (!accept(")")) {
      do {
        args.push_back(parse_or());
      } while (accept(","));
      if (!accept(")")) fail("unbalanced parentheses: missing ')' after the arguments of " + name);
    }
    return apply_function(name, args);
  }

  const std::string& text_;
  ExpressionContext& context_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

bool ExpressionContext::is_file(const std::string& path) {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error) && ::access(path.c_str(), R_OK) == 0;
}

double evaluate_expression(const std::string& text, ExpressionContext& context) {
  try {
    return Parser(text, context).parse_all();
  } catch (const ExpressionError& error) {
    throw Error(error.message + " in expression '" + text + "'");
  }
}

}  // namespace polydem::script

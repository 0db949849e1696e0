// variable NAME equal EXPR | string TEXT | index V1 V2 ... | loop N [N2] [pad]
//              | world V1 V2 ... | universe V1 V2 ... | uloop N [pad] | delete
// Parses the words; the rules of each style live in script/variables.hpp and, for the styles of
// partitioned runs, script/sweep_variables.hpp.
#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "script/sweep_variables.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

const char* const kUsage =
    "variable NAME equal EXPR | string TEXT | index V1 V2 ... | loop N [N2] [pad] | world V1 ... |"
    " universe V1 ... | uloop N [pad] | delete";

// Words from `from` on, joined by single blanks: `variable a equal v_b + 1` needs no quotes.
std::string join(const Args& args, std::size_t from) {
  std::string text;
  for (std::size_t index = from; index < args.size(); ++index) {
    if (index > from) text += ' ';
    text += args[index];
  }
  return text;
}

// A trailing `pad` word of loop and uloop; removed from the numbers.
bool take_pad(Args& numbers) {
  if (numbers.empty() || numbers.back() != "pad") return false;
  numbers.pop_back();
  return true;
}

// At most `count` numbers, and at least one.
void require_numbers(const Args& numbers, std::size_t count) {
  if (numbers.empty()) throw Error(std::string("expected a number of values: ") + kUsage);
  if (numbers.size() > count) {
    throw Error("unexpected argument '" + numbers[count] + "': " + kUsage);
  }
}

long loop_count(const std::string& style, const std::string& name, const std::string& word) {
  long count = parse_integer(word, "N");
  if (count < 1) throw Error(style + " variable '" + name + "' needs N >= 1, got " + word);
  return count;
}

void define_loop(Variables& variables, const std::string& name, const Args& args) {
  Args numbers(args.begin() + 2, args.end());
  bool pad = take_pad(numbers);
  require_numbers(numbers, 2);
  if (numbers.size() == 1) {
    variables.add_loop(name, 1, loop_count("loop", name, numbers[0]), pad);
    return;
  }
  variables.add_loop(name, parse_integer(numbers[0], "N1"), parse_integer(numbers[1], "N2"), pad);
}

void define_uloop_words(Interpreter& interpreter, const std::string& name, const Args& args) {
  Args numbers(args.begin() + 2, args.end());
  bool pad = take_pad(numbers);
  require_numbers(numbers, 1);
  define_uloop(interpreter.variables(), interpreter.universe(), name,
               loop_count("uloop", name, numbers[0]), pad);
}

void execute_variable(Context& context, const Args& args) {
  require_args(args, 2, kUsage);
  Variables& variables = context.interpreter.variables();
  const std::string& name = args[0];
  const std::string& style = args[1];
  if (style == "delete") {
    require_at_most_args(args, 2, kUsage);
    variables.remove(name);
    return;
  }
  require_args(args, 3, kUsage);
  if (style == "equal") {
    variables.set_equal(name, join(args, 2));
  } else if (style == "string") {
    variables.set_string(name, join(args, 2));
  } else if (style == "index") {
    variables.add_index(name, Args(args.begin() + 2, args.end()));
  } else if (style == "loop") {
    define_loop(variables, name, args);
  } else if (style == "world") {
    define_world(variables, context.interpreter.universe(), name,
                 Args(args.begin() + 2, args.end()));
  } else if (style == "universe") {
    define_universe(variables, context.interpreter.universe(), name,
                    Args(args.begin() + 2, args.end()));
  } else if (style == "uloop") {
    define_uloop_words(context.interpreter, name, args);
  } else {
    throw Error("unknown variable style '" + style + "': expected equal, string, index, loop," +
                " world, universe, uloop or delete");
  }
}

}  // namespace

void register_command_variable(Registry& registry) {
  registry.add({"variable",
                "define a variable (equal, string, index, loop, world, universe or uloop style)"
                " or delete one",
                execute_variable});
}

}  // namespace polydem::script

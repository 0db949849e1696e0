// variable NAME equal EXPR | string TEXT | index V1 V2 ... | loop N [N2] | delete
// Parses the words; the rules of each style live in script/variables.hpp.
#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

const char* const kUsage =
    "variable NAME equal EXPR | string TEXT | index V1 V2 ... | loop N [N2] | delete";

// Words from `from` on, joined by single blanks: `variable a equal v_b + 1` needs no quotes.
std::string join(const Args& args, std::size_t from) {
  std::string text;
  for (std::size_t index = from; index < args.size(); ++index) {
    if (index > from) text += ' ';
    text += args[index];
  }
  return text;
}

void define_loop(Variables& variables, const std::string& name, const Args& args) {
  require_at_most_args(args, 4, kUsage);
  if (args.size() == 3) {
    long count = parse_integer(args[2], "N");
    if (count < 1) throw Error("loop variable '" + name + "' needs N >= 1, got " + args[2]);
    variables.add_loop(name, 1, count);
    return;
  }
  variables.add_loop(name, parse_integer(args[2], "N1"), parse_integer(args[3], "N2"));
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
  } else {
    throw Error("unknown variable style '" + style + "': expected equal, string, index, loop" +
                " or delete");
  }
}

}  // namespace

void register_command_variable(Registry& registry) {
  registry.add({"variable", "define a variable (equal, string, index or loop style) or delete one",
                execute_variable});
}

}  // namespace polydem::script

// echo none|screen|log|both
#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

const char* const kUsage = "echo none|screen|log|both";

void execute_echo(Context& context, const Args& args) {
  require_args(args, 1, kUsage);
  require_at_most_args(args, 1, kUsage);
  std::optional<Echo> echo = echo_from_word(args[0]);
  if (!echo) throw Error("expected none, screen, log or both, got '" + args[0] + "'");
  context.interpreter.set_echo(*echo);
}

}  // namespace

void register_command_echo(Registry& registry) {
  registry.add(
      {"echo", "choose where each command is echoed: none, screen, log or both", execute_echo});
}

}  // namespace polydem::script

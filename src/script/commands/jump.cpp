// jump SELF|FILE [LABEL]
#include "script/args.hpp"
#include "script/interpreter.hpp"

namespace polydem::script {

namespace {

const char* const kUsage = "jump SELF|FILE [LABEL]";

void execute_jump(Context& context, const Args& args) {
  require_args(args, 1, kUsage);
  require_at_most_args(args, 2, kUsage);
  context.interpreter.jump(args[0], args.size() == 2 ? args[1] : std::string());
}

}  // namespace

void register_command_jump(Registry& registry) {
  registry.add(
      {"jump", "go on reading at a label of this file (SELF) or of another file", execute_jump});
}

}  // namespace polydem::script

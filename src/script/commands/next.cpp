// next NAME [NAME ...]
#include "script/args.hpp"
#include "script/interpreter.hpp"

namespace polydem::script {

namespace {

void execute_next(Context& context, const Args& args) {
  require_args(args, 1, "next NAME [NAME ...]");
  context.interpreter.next(args);
}

}  // namespace

void register_command_next(Registry& registry) {
  registry.add({"next", "move index or loop variables to their next value", execute_next});
}

}  // namespace polydem::script

// include FILE
#include "script/args.hpp"
#include "script/interpreter.hpp"

namespace polydem::script {

namespace {

const char* const kUsage = "include FILE";

void execute_include(Context& context, const Args& args) {
  require_args(args, 1, kUsage);
  require_at_most_args(args, 1, kUsage);
  context.interpreter.include(args[0]);
}

}  // namespace

void register_command_include(Registry& registry) {
  registry.add(
      {"include", "read and run the commands of another deck file, then go on", execute_include});
}

}  // namespace polydem::script

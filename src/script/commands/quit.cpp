// quit [STATUS]
#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

const char* const kUsage = "quit [STATUS]";

void execute_quit(Context& context, const Args& args) {
  require_at_most_args(args, 1, kUsage);
  long status = args.empty() ? 0 : parse_integer(args[0], "STATUS");
  // A process exit status is one byte; anything else would be reported modulo 256.
  if (status < 0 || status > 255) throw Error("the exit status must be 0 to 255, got " + args[0]);
  context.interpreter.quit(static_cast<int>(status));
}

}  // namespace

void register_command_quit(Registry& registry) {
  registry.add({"quit", "stop reading the deck and exit with a status (default 0)", execute_quit});
}

}  // namespace polydem::script

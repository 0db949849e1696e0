// log FILE [append] | log none
#include "util/log.hpp"

#include "script/args.hpp"
#include "script/interpreter.hpp"

namespace polydem::script {

namespace {

const char* const kUsage = "log FILE [append] | log none";

void execute_log(Context& context, const Args& args) {
  require_args(args, 1, kUsage);
  if (args[0] == "none") {
    require_at_most_args(args, 1, kUsage);
    context.log.close_file();
    return;
  }
  Keywords keywords(args, 1, {{"append", 0}});
  context.interpreter.require_file_access("log");
  context.log.open_file(args[0], keywords.has("append"));
}

}  // namespace

void register_command_log(Registry& registry) {
  registry.add(
      {"log", "write the log to another file (or append to it), or close it", execute_log});
}

}  // namespace polydem::script

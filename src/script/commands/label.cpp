// label NAME
// A label does nothing when it runs: jump finds it by reading the file's lines.
#include "script/args.hpp"
#include "script/interpreter.hpp"

namespace polydem::script {

namespace {

const char* const kUsage = "label NAME";

void execute_label(Context&, const Args& args) {
  require_args(args, 1, kUsage);
  require_at_most_args(args, 1, kUsage);
}

}  // namespace

void register_command_label(Registry& registry) {
  registry.add({"label", "mark a place in the deck for jump", execute_label});
}

}  // namespace polydem::script

// restart N FILE | restart 0: a checkpoint every N steps (io/restart_writer.hpp).
#include "io/files.hpp"
#include "io/restart_writer.hpp"
#include "script/args.hpp"
#include "script/output_files.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

// `path` is a file of the checkpoint pattern: the pattern itself, or, with a `*`, the pattern
// with digits in place of the `*`.
bool is_file_of_pattern(const std::string& path, const std::string& pattern) {
  const std::size_t star = pattern.find('*');
  if (star == std::string::npos) return same_file(path, pattern);
  return is_numbered_file(path, pattern.substr(0, star), pattern.substr(star + 1));
}

}  // namespace

void register_command_restart(Registry& registry) {
  registry.add(
      {"restart", "write a restart checkpoint every N steps", [](Context& ctx, const Args& args) {
         const std::string usage = "restart N FILE | restart 0";
         require_args(args, 1, usage);
         const long every = parse_integer(args[0], "N");
         if (every < 0) throw Error("restart interval N must be non-negative");
         if (every == 0) {
           require_at_most_args(args, 1, usage);
           ctx.sim.remove_writer(RestartWriter::kId);
           return;
         }
         require_args(args, 2, usage);
         require_at_most_args(args, 2, usage);
         const std::string& pattern = args[1];
         refuse_deck_overwrite_if(
             ctx.interpreter,
             [&](const std::string& deck) { return is_file_of_pattern(deck, pattern); },
             "a checkpoint of '" + pattern + "'");
         ctx.sim.add_writer(std::make_unique<RestartWriter>(every, pattern));
       }});
}

}  // namespace polydem::script

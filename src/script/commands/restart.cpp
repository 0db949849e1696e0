// restart N FILE | restart 0: a checkpoint every N steps (io/restart_writer.hpp).
#include "io/restart_writer.hpp"
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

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
         ctx.sim.add_writer(std::make_unique<RestartWriter>(every, args[1]));
       }});
}

}  // namespace polydem::script

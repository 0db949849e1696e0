// run N: advance N time steps with thermo output and dumps.
#include "io/thermo_writer.hpp"
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

void register_command_run(Registry& registry) {
  registry.add({"run", "run N time steps", [](Context& ctx, const Args& args) {
                  require_args(args, 1, "run N");
                  if (args.size() > 1) throw Error("run takes one value");
                  const long n = parse_integer(args[0], "N");
                  if (n < 0) throw Error("number of steps must be non-negative");
                  thermo_writer(ctx.sim);
                  ctx.sim.run(n);
                }});
}

}  // namespace polydem::script

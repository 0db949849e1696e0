// thermo N: a thermo row every N steps (0: first and last step of each run only).
#include "io/thermo_writer.hpp"
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

void register_command_thermo(Registry& registry) {
  registry.add({"thermo", "print thermo output every N steps", [](Context& ctx, const Args& args) {
                  require_args(args, 1, "thermo N");
                  if (args.size() > 1) throw Error("thermo takes one value");
                  const long n = parse_integer(args[0], "N");
                  if (n < 0) throw Error("thermo interval must be non-negative");
                  thermo_writer(ctx.sim).set_every(n);
                }});
}

}  // namespace polydem::script

// gravity GX GY (m/s^2)
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

void register_command_gravity(Registry& registry) {
  registry.add(
      {"gravity", "set the gravitational acceleration (m/s^2)", [](Context& ctx, const Args& args) {
         require_args(args, 2, "gravity GX GY");
         if (args.size() > 2) throw Error("gravity takes two values");
         ctx.sim.set_gravity({parse_number(args[0], "gx"), parse_number(args[1], "gy")});
       }});
}

}  // namespace polydem::script

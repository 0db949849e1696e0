// thickness T: out-of-plane thickness of the 2D slab; masses are density * area * T and stresses
// force / (length * T).
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

void register_command_thickness(Registry& registry) {
  registry.add({"thickness", "set the out-of-plane thickness of the slab (m)",
                [](Context& ctx, const Args& args) {
                  require_args(args, 1, "thickness T");
                  if (args.size() > 1) throw Error("thickness takes one value");
                  ctx.sim.set_thickness(parse_number(args[0], "thickness"));
                }});
}

}  // namespace polydem::script

// thermo_style custom KEYWORD ...
#include "io/thermo_writer.hpp"
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

void register_command_thermo_style(Registry& registry) {
  registry.add({"thermo_style", "choose the thermo keywords", [](Context& ctx, const Args& args) {
                  require_args(args, 2, "thermo_style custom KEYWORD ...");
                  if (args[0] != "custom")
                    throw Error("thermo style '" + args[0] + "' is unknown (available: custom)");
                  thermo_writer(ctx.sim).set_keywords(Args(args.begin() + 1, args.end()));
                }});
}

}  // namespace polydem::script

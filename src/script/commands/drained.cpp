// drained: the next shear is drained (lateral walls servo at sigma3).
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

void register_command_drained(Registry& registry) {
  registry.add({"drained", "the next shear is drained", [](Context& ctx, const Args& args) {
                  require_at_most_args(args, 0, "drained");
                  set_drainage(ctx.sim, Drainage::Drained, ctx.sim.lab().cylinder);
                }});
}

}  // namespace polydem::script

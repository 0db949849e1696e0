// read_restart FILE: replace the model and state by those of a restart file (io/restart.hpp).
#include "io/restart.hpp"
#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "sim/simulation.hpp"
#include "util/log.hpp"

namespace polydem::script {

void register_command_read_restart(Registry& registry) {
  registry.add({"read_restart", "read the state from an HDF5 restart file",
                [](Context& ctx, const Args& args) {
                  require_args(args, 1, "read_restart FILE");
                  require_at_most_args(args, 1, "read_restart FILE");
                  const std::string path = latest_restart_file(args[0]);
                  for (const std::string& group : read_restart(ctx.sim, path))
                    ctx.interpreter.warning("restart file " + path + ": ignored group /" + group +
                                            " (not known to this version of polydem)");
                  ctx.log.line("Read restart file " + path + ": step " +
                               std::to_string(ctx.sim.step) + ", " +
                               std::to_string(ctx.sim.particles.size()) + " particles, " +
                               std::to_string(ctx.sim.contacts.size()) + " contacts");
                }});
}

}  // namespace polydem::script

// write_restart FILE: save the model and state to an HDF5 restart file now (io/restart.hpp).
#include "io/restart.hpp"
#include "script/args.hpp"
#include "script/output_files.hpp"
#include "sim/simulation.hpp"
#include "util/log.hpp"

namespace polydem::script {

void register_command_write_restart(Registry& registry) {
  registry.add({"write_restart", "save the state to an HDF5 restart file",
                [](Context& ctx, const Args& args) {
                  require_args(args, 1, "write_restart FILE");
                  require_at_most_args(args, 1, "write_restart FILE");
                  const std::string path = restart_file_name(args[0], ctx.sim.step());
                  refuse_deck_overwrite(ctx.interpreter, path, "the restart file");
                  write_restart(ctx.sim, path);
                  ctx.log.line("Wrote restart file " + path + " at step " +
                               std::to_string(ctx.sim.step()) + " (" +
                               std::to_string(ctx.sim.particles().size()) + " particles)");
                }});
}

}  // namespace polydem::script

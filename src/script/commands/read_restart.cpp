// read_restart FILE: replace the model and state by those of a restart file (io/restart.hpp).
#include "io/restart.hpp"
#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "sim/simulation.hpp"
#include "util/log.hpp"

namespace polydem::script {

namespace {

void read_restart_command(Context& ctx, const Args& args) {
  require_args(args, 1, "read_restart FILE");
  require_at_most_args(args, 1, "read_restart FILE");
  Simulation& sim = ctx.sim;
  const std::string path = latest_restart_file(args[0]);
  for (const std::string& group : read_restart(sim, path))
    ctx.interpreter.warning("restart file " + path + ": ignored group /" + group +
                            " (not known to this version of polydem)");
  ctx.interpreter.set_state_from_restart(true);
  // The dumps declared before go on from the state read (their series never go back in time).
  for (const auto& writer : sim.writers()) writer->state_read(sim);
  // A restart holds positions, velocities and springs, not forces: evaluate them now (without
  // changing the state, as a run's setup does), so that contact counts, wall stresses and
  // every keyword are current at once, not only after a `run 0`.
  const std::size_t stored_contacts = sim.contacts().size();
  if (!sim.particles().empty()) sim.setup_forces();
  ctx.log.line("Read restart file " + path + ": step " + std::to_string(sim.step()) + ", " +
               std::to_string(sim.particles().size()) + " particles, " +
               std::to_string(stored_contacts) + " contacts");
}

}  // namespace

void register_command_read_restart(Registry& registry) {
  registry.add({"read_restart", "read the state from an HDF5 restart file", read_restart_command});
}

}  // namespace polydem::script

// clear
// Resets the simulation only; the deck's variables, labels, log file and echo setting stay, as
// in LAMMPS, so that one deck can run several independent simulations in a loop.
#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "sim/simulation.hpp"

namespace polydem::script {

namespace {

void execute_clear(Context& context, const Args& args) {
  require_at_most_args(args, 0, "clear");
  context.sim.clear();
  context.interpreter.set_state_from_restart(false);
}

}  // namespace

void register_command_clear(Registry& registry) {
  registry.add(
      {"clear", "delete the simulation's state and settings; variables stay", execute_clear});
}

}  // namespace polydem::script

// units si: polydem works in SI units only; the command exists so that LAMMPS-style decks read
// naturally and a deck written for other units fails loudly instead of running wrong.
#include "script/args.hpp"
#include "util/error.hpp"

namespace polydem::script {

void register_command_units(Registry& registry) {
  registry.add({"units", "set the unit system (only si)", [](Context&, const Args& args) {
                  require_args(args, 1, "units si");
                  if (args.size() > 1) throw Error("units takes one word");
                  if (args[0] != "si")
                    throw Error("unit style '" + args[0] +
                                "' is not supported: polydem works in si");
                }});
}

}  // namespace polydem::script

// atom_modify sort NFREQ BINSIZE: how often the particles are re-ordered in memory along rows of
// bins (LAMMPS's atom_modify sort), and the bin size. Ids do not change; the sort puts
// neighbours next to each other in memory, for speed.
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

constexpr const char* kUsage = "atom_modify sort NFREQ BINSIZE";

void atom_modify_command(Context& ctx, const Args& args) {
  require_args(args, 1, kUsage);
  if (args[0] != "sort")
    throw Error("unknown keyword '" + args[0] + "' (polydem knows only 'sort'): " + kUsage);
  if (args.size() != 3) throw Error("sort takes two values: " + std::string(kUsage));
  const long every = parse_integer(args[1], "NFREQ");
  const double bin = parse_number(args[2], "BINSIZE");
  if (every < 0) throw Error("NFREQ must be 0 (never sort) or a positive number of steps");
  if (!(bin >= 0.0)) throw Error("BINSIZE must be 0 (automatic) or a positive length (m)");
  ctx.sim.set_sort(every, bin);
}

}  // namespace

void register_command_atom_modify(Registry& registry) {
  registry.add({"atom_modify", "how often particles are sorted in memory (performance)",
                atom_modify_command});
}

}  // namespace polydem::script

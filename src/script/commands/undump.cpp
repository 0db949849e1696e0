// undump ID: stop the dump ID (its files stay).
#include "io/dump_writer.hpp"
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

void register_command_undump(Registry& registry) {
  registry.add({"undump", "stop a dump", [](Context& ctx, const Args& args) {
                  require_args(args, 1, "undump ID");
                  require_at_most_args(args, 1, "undump ID");
                  if (!ctx.sim.remove_writer(DumpWriter::writer_id(args[0])))
                    throw Error("no dump with ID '" + args[0] + "'");
                }});
}

}  // namespace polydem::script

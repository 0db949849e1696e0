// dump ID KIND N FILE: a VTK snapshot of KIND every N steps (io/dump_writer.hpp).
#include <cctype>

#include "io/dump_kind.hpp"
#include "io/dump_writer.hpp"
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

std::string usage() {
  std::string kinds;
  for (const std::string& k : dump_kind_names()) kinds += (kinds.empty() ? "" : "|") + k;
  return "dump ID " + kinds + " N FILE";
}

// IDs name files and appear in messages: letters, digits and underscores, as in LAMMPS.
void check_id(const std::string& id) {
  bool ok = !id.empty();
  for (char c : id) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!ok) throw Error("dump ID '" + id + "' must be letters, digits and underscores");
}

void dump_command(Context& ctx, const Args& args) {
  require_args(args, 4, usage());
  require_at_most_args(args, 4, usage());
  const std::string& id = args[0];
  check_id(id);
  if (ctx.sim.find_writer(DumpWriter::writer_id(id)))
    throw Error("dump ID '" + id + "' is already in use (undump it first)");
  std::unique_ptr<DumpKind> kind = make_dump_kind(args[1]);
  const long every = parse_integer(args[2], "N");
  if (every < 1) throw Error("dump interval N must be a positive integer");
  ctx.sim.add_writer(std::make_unique<DumpWriter>(id, std::move(kind), every, args[3]));
}

}  // namespace

void register_command_dump(Registry& registry) {
  registry.add(
      {"dump", "write VTK snapshots of particles, contacts or walls every N steps", dump_command});
}

}  // namespace polydem::script

// dump ID KIND N FILE | dump ID KIND strain DE FILE: a VTK snapshot of KIND every N steps, or
// every DE of axial strain during a shear (io/dump_writer.hpp).
#include <cctype>

#include "io/dump_kind.hpp"
#include "io/dump_writer.hpp"
#include "io/files.hpp"
#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "script/output_files.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

std::string usage() {
  std::string kinds;
  for (const std::string& k : dump_kind_names()) kinds += (kinds.empty() ? "" : "|") + k;
  return "dump ID " + kinds + " N|strain DE FILE [append yes|no]";
}

// IDs name files and appear in messages: letters, digits and underscores, as in LAMMPS.
void check_id(const std::string& id) {
  bool ok = !id.empty();
  for (char c : id) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!ok) throw Error("dump ID '" + id + "' must be letters, digits and underscores");
}

// Two dumps of one base would overwrite each other's snapshots and collection.
void refuse_shared_base(const Simulation& sim, const DumpWriter& dump) {
  for (const auto& writer : sim.writers()) {
    const auto* other = dynamic_cast<const DumpWriter*>(writer.get());
    if (other && same_file(other->base(), dump.base()))
      throw Error("dump " + dump.dump_id() + ": the files " + dump.base() +
                  "_*.vtp are those of dump " + other->dump_id() +
                  ": give each dump its own file name");
  }
}

void dump_command(Context& ctx, const Args& args) {
  const bool by_strain = args.size() > 2 && args[2] == "strain";
  const std::size_t count = by_strain ? 5 : 4;
  require_args(args, count, usage());
  require_at_most_args(args, count + 2, usage());
  // append yes|no: continue an existing FILE.pvd; by default after read_restart only.
  bool append = ctx.interpreter.state_from_restart();
  if (args.size() > count && args[count] != "append") require_at_most_args(args, count, usage());
  if (args.size() > count) {
    const Keywords kw(args, count, {{"append", 1}});
    append = parse_yes_no(kw.word("append", "no"), "append");
  }
  const std::string& id = args[0];
  check_id(id);
  if (ctx.sim.find_writer(DumpWriter::writer_id(id)))
    throw Error("dump ID '" + id + "' is already in use (undump it first)");
  std::unique_ptr<DumpKind> kind = make_dump_kind(args[1]);
  OutputInterval interval = OutputInterval::steps(1);
  if (by_strain) {
    interval = OutputInterval::axial_strain(parse_number(args[3], "DE"));
  } else {
    const long every = parse_integer(args[2], "N");
    if (every < 1) throw Error("dump interval N must be a positive integer");
    interval = OutputInterval::steps(every);
  }
  auto dump = std::make_unique<DumpWriter>(id, std::move(kind), interval, args[count - 1]);
  refuse_shared_base(ctx.sim, *dump);
  refuse_deck_overwrite_if(
      ctx.interpreter, [&](const std::string& deck) { return dump->owns_path(deck); },
      "a file of dump " + id + " (" + dump->base() + ".pvd, " + dump->base() + "_*.vtp)");
  if (append) dump->continue_series(ctx.sim);
  ctx.sim.add_writer(std::move(dump));
}

}  // namespace

void register_command_dump(Registry& registry) {
  registry.add({"dump",
                "write VTK snapshots of particles, contacts, walls or pores every N steps or DE "
                "of axial strain",
                dump_command});
}

}  // namespace polydem::script

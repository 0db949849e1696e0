// write_dump ID|KIND FILE: one VTK snapshot of the current state now (as LAMMPS's write_dump).
#include <vtkPolyData.h>

#include "io/dump_kind.hpp"
#include "io/dump_writer.hpp"
#include "io/files.hpp"
#include "io/vtk_polydata.hpp"
#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "script/output_files.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"
#include "util/suggest.hpp"

namespace polydem::script {

namespace {

constexpr const char* kUsage = "write_dump ID|KIND FILE";

// The kind of a dump ID, else of a kind name; the error lists both.
std::unique_ptr<DumpKind> kind_of(const Simulation& sim, const std::string& word) {
  std::vector<std::string> names;
  for (const auto& writer : sim.writers()) {
    if (const auto* dump = dynamic_cast<const DumpWriter*>(writer.get())) {
      if (dump->dump_id() == word) return make_dump_kind(dump->kind().name());
      names.push_back(dump->dump_id());
    }
  }
  const std::vector<std::string> kinds = dump_kind_names();
  if (std::find(kinds.begin(), kinds.end(), word) != kinds.end()) return make_dump_kind(word);
  names.insert(names.begin(), kinds.begin(), kinds.end());
  throw Error("'" + word + "' is neither a dump ID nor a dump kind" + available_words(word, names));
}

void write_dump_command(Context& ctx, const Args& args) {
  require_args(args, 2, kUsage);
  require_at_most_args(args, 2, kUsage);
  Simulation& sim = ctx.sim;
  std::unique_ptr<DumpKind> kind = kind_of(sim, args[0]);
  const std::string path = single_snapshot_path(args[1]);
  refuse_deck_overwrite(ctx.interpreter, path, "the snapshot");
  // Forces, contacts and stresses of the current positions, as at the start of a run.
  if (!sim.particles().empty()) sim.setup_forces();
  ensure_parent_directory(path);
  vtkSmartPointer<vtkPolyData> data = kind->snapshot(sim);
  add_time(data, sim.time(), sim.step());
  write_vtp(data, path);
  ctx.log.line("Wrote " + kind->name() + " snapshot " + path + " at step " +
               std::to_string(sim.step()));
}

}  // namespace

void register_command_write_dump(Registry& registry) {
  registry.add({"write_dump", "write one VTK snapshot of particles, contacts, walls or pores now",
                write_dump_command});
}

}  // namespace polydem::script

#pragma once
// `dump ID KIND N FILE`: a writer that saves a VTK snapshot of one kind every N steps, as in
// LAMMPS: at the start of every run whose first step is a multiple of N (so `run 0` writes the
// current state) and after every step that is a multiple of N, never twice for the same step.
// Snapshot k goes to FILE_STEP.vtp (the step zero-padded to kStepDigits so the files sort), and
// the collection FILE.pvd lists every snapshot of this dump with its time.
#include <memory>
#include <string>

#include "io/dump_kind.hpp"
#include "io/pvd.hpp"
#include "sim/component.hpp"

namespace polydem {

class DumpWriter : public Writer {
public:
  static constexpr int kStepDigits = 10;

  // Dumps live in the simulation's writer list under "dump:ID", so a dump ID never clashes
  // with the thermo or restart writers.
  static std::string writer_id(const std::string& dump_id) { return "dump:" + dump_id; }

  // `file`: the base name; a trailing ".vtp" is dropped. Throws polydem::Error for every < 1
  // or an empty file name.
  DumpWriter(const std::string& dump_id, std::unique_ptr<DumpKind> kind, long every,
             const std::string& file);

  const std::string& dump_id() const { return dump_id_; }
  const DumpKind& kind() const { return *kind_; }
  long every() const { return every_; }
  const std::string& base() const { return base_; }
  std::string snapshot_path(long step) const;
  const PvdCollection& collection() const { return collection_; }

  void start_of_run(const Simulation& sim) override;
  void after_step(const Simulation& sim, bool last) override;

  // Writes the snapshot of the current step now (if not written yet) and updates the .pvd.
  void write_snapshot(const Simulation& sim);

private:
  std::string dump_id_;
  std::unique_ptr<DumpKind> kind_;
  long every_;
  std::string base_;
  PvdCollection collection_;
  long last_written_step_ = -1;
};

}  // namespace polydem

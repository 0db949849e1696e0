#pragma once
// `dump ID KIND N FILE` (or `strain DE` for N): a writer that saves a VTK snapshot of one kind
// when its interval is due, as in LAMMPS: at the start of every run whose first step is due
// (a step multiple of N, so `run 0` writes the current state; any run start for a strain
// interval), after every due step, and -- unlike LAMMPS, so that the state a run or a stage
// ends in (a converged consolidation, a shear at its target strain) is always in the series --
// at the last step of every run. A step is never written twice. Snapshot k goes to
// FILE_STEP.vtp (the step zero-padded to kStepDigits so the files sort), and the collection
// FILE.pvd lists every snapshot of this dump with its time. A series continues across
// read_restart: the snapshots after the state read are dropped from the collection (in the same
// deck, or in a resume deck that declares the dump again), so its times never go back.
#include <memory>
#include <string>

#include "io/dump_kind.hpp"
#include "io/output_interval.hpp"
#include "io/pvd.hpp"
#include "sim/component.hpp"

namespace polydem {

class DumpWriter : public Writer {
public:
  static constexpr int kStepDigits = 10;

  // Dumps live in the simulation's writer list under "dump:ID", so a dump ID never clashes
  // with the thermo or restart writers.
  static std::string writer_id(const std::string& dump_id) { return "dump:" + dump_id; }

  // `file`: the base name; a trailing ".vtp" is dropped. Throws polydem::Error for an interval
  // of no steps or an empty file name.
  DumpWriter(const std::string& dump_id, std::unique_ptr<DumpKind> kind, OutputInterval interval,
             const std::string& file);
  DumpWriter(const std::string& dump_id, std::unique_ptr<DumpKind> kind, long every,
             const std::string& file);

  const std::string& dump_id() const { return dump_id_; }
  const DumpKind& kind() const { return *kind_; }
  const OutputInterval& interval() const { return interval_; }
  const std::string& base() const { return base_; }
  std::string snapshot_path(long step) const;
  // True when `path` is one of this dump's files: FILE.pvd or FILE_<digits>.vtp.
  bool owns_path(const std::string& path) const;
  const PvdCollection& collection() const { return collection_; }

  // Continues the series of an existing FILE.pvd (`dump ... append yes`, the default after
  // read_restart): its snapshots up to the current time are kept, later ones dropped, and the
  // snapshot of the current step is not written again when the series has it. Throws
  // polydem::Error when FILE.pvd is not a collection.
  void continue_series(const Simulation& sim);

  void start_of_run(const Simulation& sim) override;
  void after_step(const Simulation& sim, bool last) override;
  bool due(const Simulation& sim, bool last) const override;
  void end_of_run(const Simulation& sim) override;
  void state_read(const Simulation& sim) override;

  // Writes the snapshot of the current step now (if not written yet) and updates the .pvd.
  void write_snapshot(const Simulation& sim);

private:
  // After the collection was cut back to the current time: is its last entry this step's?
  void note_written_snapshot(const Simulation& sim);
  std::string dump_id_;
  std::unique_ptr<DumpKind> kind_;
  OutputInterval interval_;
  std::string base_;
  PvdCollection collection_;
  long last_written_step_ = -1;
};

// `file` with ".vtp" added unless it ends so: the file of a single snapshot (`write_dump`).
std::string single_snapshot_path(const std::string& file);

}  // namespace polydem

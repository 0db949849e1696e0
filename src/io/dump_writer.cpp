#include "io/dump_writer.hpp"

#include <vtkPolyData.h>

#include <cstdio>
#include <filesystem>

#include "io/files.hpp"
#include "io/vtk_polydata.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem {

namespace {

const std::string kVtp = ".vtp";

bool ends_with(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

std::string base_name(const std::string& file) {
  if (file.size() > kVtp.size() && ends_with(file, kVtp))
    return file.substr(0, file.size() - kVtp.size());
  return file;
}

}  // namespace

DumpWriter::DumpWriter(const std::string& dump_id, std::unique_ptr<DumpKind> kind,
                       OutputInterval interval, const std::string& file)
    : Writer(writer_id(dump_id)),
      dump_id_(dump_id),
      kind_(std::move(kind)),
      interval_(interval),
      base_(base_name(file)),
      collection_(base_ + ".pvd") {
  if (!kind_) throw Error("dump " + dump_id + ": no kind");
  if (!interval_.by_strain() && interval_.every_steps() < 1)
    throw Error("dump " + dump_id + ": the interval N must be at least 1");
  if (file.empty() || base_.empty() || base_.back() == '/')
    throw Error("dump " + dump_id + ": the file name '" + file + "' is empty");
}

DumpWriter::DumpWriter(const std::string& dump_id, std::unique_ptr<DumpKind> kind, long every,
                       const std::string& file)
    : DumpWriter(dump_id, std::move(kind), OutputInterval::steps(std::max(every, 0L)), file) {}

std::string DumpWriter::snapshot_path(long step) const {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%0*ld", kStepDigits, step);
  return base_ + "_" + digits + kVtp;
}

bool DumpWriter::owns_path(const std::string& path) const {
  return same_file(path, collection_.path()) || is_numbered_file(path, base_ + "_", kVtp);
}

void DumpWriter::note_written_snapshot(const Simulation& sim) {
  const std::vector<PvdCollection::Entry>& entries = collection_.entries();
  const std::string own = std::filesystem::path(snapshot_path(sim.step())).filename().string();
  const bool has_this_step = !entries.empty() && entries.back().time == sim.time() &&
                             std::filesystem::path(entries.back().file).filename() == own;
  last_written_step_ = has_this_step ? sim.step() : -1;
}

void DumpWriter::continue_series(const Simulation& sim) {
  collection_.continue_file(sim.time());
  note_written_snapshot(sim);
}

void DumpWriter::state_read(const Simulation& sim) {
  collection_.drop_after(sim.time());
  note_written_snapshot(sim);
}

void DumpWriter::end_of_run(const Simulation&) { collection_.sync(); }

void DumpWriter::start_of_run(const Simulation& sim) {
  if (interval_.by_strain() || interval_.due(sim)) write_snapshot(sim);
  interval_.mark_written(sim);
}

bool DumpWriter::due(const Simulation& sim, bool last) const { return last || interval_.due(sim); }

void DumpWriter::after_step(const Simulation& sim, bool last) {
  // The only work on a step that is not due is this test: output stays off the hot path.
  if (due(sim, last)) write_snapshot(sim);
}

void DumpWriter::write_snapshot(const Simulation& sim) {
  if (sim.step() == last_written_step_) return;
  const std::string path = snapshot_path(sim.step());
  ensure_parent_directory(path);
  vtkSmartPointer<vtkPolyData> data = kind_->snapshot(sim);
  add_time(data, sim.time(), sim.step());
  write_vtp(data, path);
  last_written_step_ = sim.step();
  interval_.mark_written(sim);
  collection_.add(sim.time(), path);
}

std::string single_snapshot_path(const std::string& file) {
  return ends_with(file, kVtp) ? file : file + kVtp;
}

}  // namespace polydem

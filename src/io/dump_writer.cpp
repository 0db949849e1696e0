#include "io/dump_writer.hpp"

#include <vtkPolyData.h>

#include <cstdio>

#include "io/files.hpp"
#include "io/vtk_polydata.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem {

namespace {

std::string base_name(const std::string& file) {
  const std::string extension = ".vtp";
  if (file.size() > extension.size() &&
      file.compare(file.size() - extension.size(), extension.size(), extension) == 0)
    return file.substr(0, file.size() - extension.size());
  return file;
}

}  // namespace

DumpWriter::DumpWriter(const std::string& dump_id, std::unique_ptr<DumpKind> kind, long every,
                       const std::string& file)
    : Writer(writer_id(dump_id)),
      dump_id_(dump_id),
      kind_(std::move(kind)),
      every_(every),
      base_(base_name(file)),
      collection_(base_ + ".pvd") {
  if (!kind_) throw Error("dump " + dump_id + ": no kind");
  if (every_ < 1) throw Error("dump " + dump_id + ": the interval N must be at least 1");
  if (file.empty() || base_.empty() || base_.back() == '/')
    throw Error("dump " + dump_id + ": the file name '" + file + "' is empty");
}

std::string DumpWriter::snapshot_path(long step) const {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%0*ld", kStepDigits, step);
  return base_ + "_" + digits + ".vtp";
}

void DumpWriter::start_of_run(const Simulation& sim) {
  if (sim.step % every_ == 0) write_snapshot(sim);
}

void DumpWriter::after_step(const Simulation& sim, bool /*last*/) {
  // The only work on a step that is not due is this test: output stays off the hot path.
  if (sim.step % every_ == 0) write_snapshot(sim);
}

void DumpWriter::write_snapshot(const Simulation& sim) {
  if (sim.step == last_written_step_) return;
  const std::string path = snapshot_path(sim.step);
  ensure_parent_directory(path);
  vtkSmartPointer<vtkPolyData> data = kind_->snapshot(sim);
  add_time(data, sim.time, sim.step);
  write_vtp(data, path);
  last_written_step_ = sim.step;
  collection_.add(sim.time, path);
}

}  // namespace polydem

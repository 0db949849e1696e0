#include "io/restart_writer.hpp"

#include "io/restart.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem {

RestartWriter::RestartWriter(long every, std::string pattern)
    : Writer(kId), every_(every), pattern_(std::move(pattern)) {
  if (every_ < 1) throw Error("restart: the interval N must be at least 1 (0 turns it off)");
  if (pattern_.empty()) throw Error("restart: empty file name");
  check_restart_file_pattern(pattern_);
}

void RestartWriter::start_of_run(const Simulation& sim) { run_start_step_ = sim.step(); }

bool RestartWriter::due(const Simulation& sim, bool /*last*/) const {
  return sim.step() % every_ == 0 && sim.step() != run_start_step_ &&
         sim.step() != last_written_step_;
}

void RestartWriter::after_step(const Simulation& sim, bool last) {
  if (!due(sim, last)) return;
  write_restart(sim, restart_file_name(pattern_, sim.step()));
  last_written_step_ = sim.step();
}

}  // namespace polydem

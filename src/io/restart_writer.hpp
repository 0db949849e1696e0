#pragma once
// `restart N FILE`: a checkpoint every N steps, written atomically (io/restart.hpp), so a run
// killed at any moment leaves the previous checkpoint intact. A `*` in FILE is replaced by the
// step: one file per checkpoint, nothing overwritten.
#include <string>

#include "sim/component.hpp"

namespace polydem {

class RestartWriter : public Writer {
public:
  static constexpr const char* kId = "restart";
  // Throws polydem::Error for every < 1 or an empty file name.
  RestartWriter(long every, std::string pattern);

  long every() const { return every_; }
  const std::string& pattern() const { return pattern_; }

  void start_of_run(const Simulation& sim) override;
  void after_step(const Simulation& sim, bool last) override;
  bool due(const Simulation& sim, bool last) const override;

private:
  long every_;
  std::string pattern_;
  // The step the run started from: its state is already on disk (or was just read), so a
  // checkpoint of it is not written again (LAMMPS writes none at the start of a run either).
  long run_start_step_ = -1;
  long last_written_step_ = -1;
};

}  // namespace polydem

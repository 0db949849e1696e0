#pragma once
// When a writer (thermo, dump) is due: every N steps, as in LAMMPS, or every DE of axial strain
// (`strain DE`), since a user of a biaxial test thinks in axial strain. A strain interval is due
// at the first step at which the axial strain ea of the current shear reaches the next multiple
// of DE above the last one written; outside a shear ea does not change, so such a writer writes
// only the steps every writer writes (the start and the end of a run).
#include <string>

namespace polydem {

class Simulation;

class OutputInterval {
public:
  // Every `every` steps; 0: never between the start and the end of a run.
  static OutputInterval steps(long every);
  // Every `strain` of axial strain (> 0).
  static OutputInterval axial_strain(double strain);

  bool by_strain() const { return strain_ > 0.0; }
  long every_steps() const { return steps_; }
  double every_strain() const { return strain_; }
  // "every 2000 steps", "every 0.01 of axial strain".
  std::string describe() const;

  // Is the current step due? (Steps: a multiple of N; strain: the next multiple of DE reached.)
  bool due(const Simulation& sim) const;
  // The current step was written: the next strain multiple is the one above the current strain.
  // Called at the start of every run too, so a new shear (ea back to 0) starts afresh.
  void mark_written(const Simulation& sim);

private:
  long steps_ = 0;
  double strain_ = 0.0;
  long strain_index_ = 0;  // floor(ea / DE) of the last step written
};

}  // namespace polydem

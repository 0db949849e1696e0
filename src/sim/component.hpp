#pragma once
// The kinds of work around a time step (after HOOMD-blue): a Stage is the updater that drives a
// run (servo walls for consolidation, the shear's wall motion) and says when it is finished; a
// Writer produces output (thermo rows, dumps, checkpoints) and never changes the state.
#include <string>

namespace polydem {

class Simulation;

class Stage {
public:
  virtual ~Stage() = default;
  virtual std::string name() const = 0;
  // Called once before the first step of the run.
  virtual void setup(Simulation&) {}
  // Called at the end of every step, after the second half of the integration: sets wall
  // velocities for the next step.
  virtual void end_of_step(Simulation& sim) = 0;
  virtual bool finished(const Simulation&) const { return false; }
  // Fraction of the stage done, in [0, 1], for progress lines; negative when unknown.
  virtual double progress(const Simulation&) const { return -1.0; }
  // Steps still to go at the pace the stage has now (a shear's rate in force), for the progress
  // line's time left; negative when unknown (the time left then follows the fraction done).
  virtual double steps_left(const Simulation&) const { return -1.0; }
  // What the progress line adds after the fraction done ("cycle 3.2 of 20"); empty: nothing.
  virtual std::string progress_note(const Simulation&) const { return {}; }
};

class Writer {
public:
  explicit Writer(std::string id) : id_(std::move(id)) {}
  virtual ~Writer() = default;
  const std::string& id() const { return id_; }
  // Called at the start of a run (after forces are known) and after every step; `last` marks
  // the final step of the run. The writer decides whether the step is due.
  virtual void start_of_run(const Simulation&) {}
  virtual void after_step(const Simulation& sim, bool last) = 0;
  // Whether after_step will write at this step: before a writer that is due, the step loop
  // completes the state (a pending pore network step). The default, always, is safe for a
  // writer that reads anything; writers that write every N steps say when.
  virtual bool due(const Simulation&, bool /*last*/) const { return true; }
  virtual void end_of_run(const Simulation&) {}
  // Called when read_restart has replaced the state while this writer was declared: a writer
  // whose output is a series in time (a dump's collection) drops what came after the state
  // read, so that the series continues from it instead of going back in time.
  virtual void state_read(const Simulation&) {}

private:
  std::string id_;
};

}  // namespace polydem

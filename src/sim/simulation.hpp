#pragma once
// The Simulation owns the model (shapes, materials, contact law), the state (particles, walls,
// contacts, clock), and the components that act on it (the running stage, the force terms and
// the writers), and runs the step loop. Commands call its API; it knows nothing of decks.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "boundary/walls.hpp"
#include "core/neighbor_grid.hpp"
#include "core/particles.hpp"
#include "core/shape.hpp"
#include "physics/contact_law.hpp"
#include "physics/contacts.hpp"
#include "physics/material.hpp"
#include "sim/component.hpp"
#include "sim/force_term.hpp"
#include "sim/laboratory.hpp"
#include "sim/particle_pass.hpp"
#include "sim/work_split.hpp"
#include "util/random.hpp"
#include "util/section_timer.hpp"

namespace polydem {

class Log;

constexpr long kDefaultSortEvery = 1000;  // steps between storage sorts (LAMMPS's default)
struct RunSummary {
  long steps = 0;
  double wall_seconds = 0.0;
  int threads = 1;
  std::array<double, kSectionCount> section_seconds{};  // time per section of the loop
};

class Simulation {
public:
  explicit Simulation(Log& log);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  Log& log() const { return *log_; }
  // Deletes everything but the log: back to the state of a new Simulation.
  void clear();

  // ---- model ----
  double thickness = 1.0;  // out-of-plane thickness t (m)
  ContactSettings contact;
  std::vector<Shape> shapes;
  std::vector<Material> materials;
  int find_shape(const std::string& name) const;     // -1 when absent
  int find_material(const std::string& name) const;  // -1 when absent
  void add_shape(Shape shape);           // replaces a shape of the same name if no particle uses it
  void add_material(Material material);  // replaces a material of the same name

  // ---- state ----
  Particles particles;
  Walls walls;
  Laboratory lab;
  ContactList contacts;
  NeighborGrid grid;
  Random rng;
  long step = 0;
  double time = 0.0;

  // Adds one particle at rest; throws if shape or material index is invalid.
  std::size_t add_particle(int shape, int material, Vec2 position, double angle);

  // ---- time step ----
  // Fixed step or automatic: safety * critical. set_timestep returns a warning (empty if
  // none) when the step is above 0.2 of the critical estimate; the caller shows it.
  std::string set_timestep(double dt);
  void set_timestep_auto(double safety);
  double timestep() const;  // the step in force now (auto: recomputed from the model)
  // Critical time step estimate 2 min(sqrt(m/k), sqrt(I/(k r^2))) over particles and
  // materials; 0 when there are no particles.
  double critical_timestep() const;
  bool timestep_is_auto() const { return dt_auto_; }
  double timestep_safety() const { return dt_safety_; }
  double timestep_fixed() const { return dt_fixed_; }
  // Restores the settings exactly as saved (restart), without the warning of set_timestep.
  void restore_timestep(bool automatic, double safety, double fixed) {
    dt_auto_ = automatic;
    dt_safety_ = safety;
    dt_fixed_ = fixed;
  }

  // ---- components ----
  // The force terms (sim/force_term.hpp), in the order they act. add_force replaces a term of
  // the same kind; remove_force returns whether there was one.
  void add_force(std::unique_ptr<ForceTerm> term);
  bool remove_force(const std::string& kind);
  ForceTerm* find_force(const std::string& kind) const;
  template <class Term>
  Term* find_force() const {
    return dynamic_cast<Term*>(find_force(Term::kKind));
  }
  const std::vector<std::unique_ptr<ForceTerm>>& forces() const { return forces_; }
  // Runs the force terms' deferred work (the pore network's pending step) and sets the walls'
  // forces from them: what every reader of the state between steps calls first. The run loop
  // calls it before due output, the storage sort and at the end of a run.
  void complete_force_terms();
  // The force terms' force on particle i (storage index) in the last force evaluation: what
  // Particles::force holds besides the contacts' (0 without terms).
  Vec2 term_force_on(std::size_t i) const;
  // Gravity (sim/gravity.hpp): `gravity GX GY` installs the term, (0, 0) removes it.
  void set_gravity(Vec2 acceleration);
  Vec2 gravity() const;

  void add_writer(std::unique_ptr<Writer> writer);  // replaces one with the same id
  bool remove_writer(const std::string& id);
  Writer* find_writer(const std::string& id) const;
  const std::vector<std::unique_ptr<Writer>>& writers() const { return writers_; }
  // The stage of the run in progress: null in a plain `run` and between runs. Writers label
  // their output with it (the thermo table's `stage` column).
  const Stage* stage() const { return stage_; }

  // ---- running ----
  // Runs `steps` steps, or fewer when the stage says it is finished (stage may be null).
  // Writes the LAMMPS-style Loop time / Performance summary and the time per section to the log.
  RunSummary run(long steps, Stage* stage = nullptr);
  // Evaluates forces for the current state without changing it (for output at run start).
  void setup_forces();
  // Recomputes every particle's world outline from its shape, position and angle.
  void update_outlines();
  // Largest particle-particle or particle-wall depth / radius of the last force evaluation.
  double last_max_depth_ratio() const { return max_depth_ratio_; }

  // Lower bound of the stop-the-run guard on depth / radius (blow-up detection).
  double max_depth_ratio_allowed = 0.5;
  // Storage sort (`atom_modify sort`): every `sort_every` steps (0: never), at the start of the
  // step, the particles are reordered in memory along rows of square bins of side `sort_bin`
  // (0: the largest bounding diameter), so that neighbours sit near each other in memory and
  // each thread works on its own region of the sample. Ids do not change.
  long sort_every = kDefaultSortEvery;
  double sort_bin = 0.0;
  void sort_particles();

  // Seconds between progress lines on the screen during long runs.
  double progress_interval = 5.0;

private:
  void step_once();
  // Forces at the current positions (ForceMode::Measure: nothing changes), or one time step
  // (ForceMode::Step: each particle is moved by dt as soon as its force is known).
  void compute_forces(double dt, ForceMode mode);
  // Throws when the deepest overlap of the last evaluation exceeds max_depth_ratio_allowed.
  void check_depth(const PairForceStats& pair_worst, const WallForceStats& wall_worst);
  void check_motion() const;  // throws for the particle the last step found too fast
  // The force terms' forces on particles first <= i < last into term_force_ and term_torque_.
  void sum_term_forces(long first, long last);
  // Pointers to them for the particle pass (null where no term has that order).
  ExternalForces term_forces(ForceTerm::Order order) const;
  // walls.water: the sum of the terms' forces on each wall.
  void set_wall_term_forces();
  void prepare_run();
  void log_section_table(const RunSummary& summary) const;

  Log* log_;
  double dt_fixed_ = 0.0;
  double dt_safety_ = 0.1;
  bool dt_auto_ = true;
  double dt_ = 0.0;  // step of the current run
  double max_depth_ratio_ = 0.0;
  PairTable pair_table_;
  std::vector<PairIndex> fresh_pairs_;
  std::vector<std::unique_ptr<ForceTerm>> forces_;
  // The force terms' forces and torques on the particles in this step, by ForceTerm::Order
  // (before and after the contacts); empty when no term has that order.
  std::array<std::vector<Vec2>, 2> term_force_;
  std::array<std::vector<double>, 2> term_torque_;
  std::vector<std::unique_ptr<Writer>> writers_;
  const Stage* stage_ = nullptr;
  SectionTimer timer_;
  WorkSplit split_;  // who computes what (one part per thread)
  // What one part of a step found, each part in its own cache lines (one part per thread).
  struct alignas(64) PartResult {
    PairForceStats pairs;          // deepest pair overlap
    ParticlePassResult particles;  // deepest wall overlap, wall contacts, too-fast particle
    bool moved_beyond_skin = false;
  };
  std::vector<PartResult> part_results_;
  // Found by the last step, part by part, on the particles each thread has just moved (so
  // that no serial loop reads every particle): a particle moved beyond half the skin, and the
  // first particle (storage index) that moved further than half its radius in the step.
  bool moved_beyond_skin_ = true;
  long too_fast_ = -1;
};

}  // namespace polydem

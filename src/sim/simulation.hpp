#pragma once
// The Simulation owns the model (shapes, materials, contact law), the state (particles, walls,
// contacts, clock), and the components that act on it (the running stage, the force terms and
// the writers), and runs the step loop. Commands call its API; it knows nothing of decks.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "boundary/boundary.hpp"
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
#include "sim/motion_guard.hpp"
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

// Every data member is private: the commands, the restart readers and the stages change the
// Simulation through functions that keep its invariants (a moved grain keeps its outline and
// the neighbour grid current; new contact settings, a thickness or gravity are checked by the
// one check a deck and a restart share, sim/value_checks.hpp), and read it through const
// accessors.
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
  // The out-of-plane thickness t (m): masses are rho A t, stresses force / (length t). Only
  // before particles exist (their masses follow from it).
  double thickness() const { return thickness_; }
  void set_thickness(double t);
  const ContactSettings& contact() const { return contact_; }
  void set_contact(const ContactSettings& settings);  // checked (check_contact_settings)
  // Changes some of the contact settings, then checks them: modify_contact([](auto& c) {...}).
  template <class Change>
  void modify_contact(Change change) {
    ContactSettings c = contact_;
    change(c);
    set_contact(c);
  }
  const std::vector<Shape>& shapes() const { return shapes_; }
  const std::vector<Material>& materials() const { return materials_; }
  int find_shape(const std::string& name) const;     // -1 when absent
  int find_material(const std::string& name) const;  // -1 when absent
  void add_shape(Shape shape);           // replaces a shape of the same name if no particle uses it
  void add_material(Material material);  // replaces a material of the same name
  // The model as a restart saved it (checked by its reader): the thickness and contact
  // settings (particles may exist: they are replaced next), every shape and material at once.
  void restore_model(double thickness, const ContactSettings& contact);
  void restore_shapes(std::vector<Shape> shapes);
  void restore_materials(std::vector<Material> materials);

  // ---- state ----
  const Particles& particles() const { return particles_; }
  // Adds one particle at rest; throws if shape or material index is invalid. Discards the force
  // terms made for the old geometry (discard_geometry_terms), as place_particle does when it
  // moves or turns a particle.
  std::size_t add_particle(int shape, int material, Vec2 position, double angle);
  // Moves particle i (storage index) to `position` and `angle`, or sets its motion; its
  // outline and the neighbour grid follow. Checked as a new particle would be.
  void place_particle(std::size_t i, Vec2 position, double angle);
  void set_particle_motion(std::size_t i, Vec2 velocity, double omega);
  // Every particle as a restart saved it (checked by its reader); outlines are recomputed.
  void restore_particles(Particles particles);

  // The box (boundary/boundary.hpp): four walls by default. The stages move its faces through
  // boundary(); set_boundary replaces it (the laboratory's record of the old one stays: the
  // `walls` command clears it).
  const Boundary& boundary() const { return *boundary_; }
  Boundary& boundary() { return *boundary_; }
  // Both discard the force terms made for the old geometry (discard_geometry_terms).
  void set_boundary(std::unique_ptr<Boundary> boundary);
  void set_walls(const Walls& walls);
  // The walls as a restart saved them (checked by its reader), keeping the force terms: the
  // restart's own pore network section follows.
  void restore_walls(const Walls& walls);
  // Changes the walls (their contacts and histories kept): modify_walls([](Walls& w) {...}).
  template <class Change>
  void modify_walls(Change change) {
    Walls w = walls_ ? *walls_ : Walls{};
    change(w);
    set_walls(w);
  }
  // The box as four walls, for what is made of walls (the pore mesh, the walls' dumps and
  // restart section); throws when the box is another kind.
  const Walls& walls() const;

  // What the laboratory remembers between commands (sim/laboratory.hpp): the stages and the
  // laboratory's commands write it.
  const Laboratory& lab() const { return lab_; }
  Laboratory& lab() { return lab_; }

  // The contacts of the last force evaluation (candidate pairs, forces, tangential springs).
  const ContactList& contacts() const { return contacts_; }
  // The tangential springs of the pairs as a restart saved them, by pair (checked by its
  // reader: the pairs are those of the current neighbour list).
  void restore_contacts(ContactList contacts);
  // The neighbour list of the last force evaluation (read-only: the step loop keeps it).
  const NeighborGrid& grid() const { return grid_; }
  // The neighbour list's skin (m; 0: chosen at the next run from the particles' size).
  double neighbor_skin() const { return grid_.skin(); }
  void set_neighbor_skin(double skin);

  // The deck's random generator (create_particles draws from it; restarts keep its state).
  Random& rng() { return rng_; }
  const Random& rng() const { return rng_; }

  long step() const { return step_; }
  double time() const { return time_; }
  // The clock as a restart saved it.
  void restore_clock(long step, double time);

  // ---- time step ----
  // Fixed step or automatic: safety * critical. set_timestep returns a warning (empty if
  // none) when the step is above 0.2 of the critical estimate; the caller shows it.
  std::string set_timestep(double dt);
  void set_timestep_auto(double safety);
  double timestep() const;  // the step in force now (auto: recomputed from the model)
  // Critical time step estimate 2 min(sqrt(m/k), sqrt(I/(k r^2))) over particles and
  // materials; 0 when there are no particles.
  double critical_timestep() const;
  // The critical step of the last evaluation's touching contacts together: 2 / sqrt(lambda),
  // lambda a Gershgorin bound on the largest eigenvalue of M^-1/2 K M^-1/2 over every grain's
  // (x, y, theta) (sim/timestep_contacts.cpp); 0 without contacts. Reported, not used.
  double multi_contact_timestep() const;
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
  // Removes every force term made for the grains and box as they were (the pore network of a
  // cylinder shear, ForceTerm::made_for_the_geometry) and says so in the log, naming `cause`
  // ("the box was replaced"). A cylinder shear recorded as running (lab().shearing) is then
  // over, since its water is gone: `shear resume` refuses it, and a new cylinder shear makes a
  // new network at the new geometry. Returns whether a term was removed.
  bool discard_geometry_terms(const std::string& cause);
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

  // The stop-the-run guard on depth / radius (blow-up detection): a run stops when an overlap
  // is deeper than this fraction of a grain's bounding radius (restarts hold it to (0, 1]; tests
  // of the forces on random clouds turn it off with a huge value).
  double max_depth_ratio_allowed() const { return max_depth_ratio_allowed_; }
  void set_max_depth_ratio_allowed(double ratio);
  // Storage sort (`atom_modify sort`): every `sort_every` steps (0: never), at the start of the
  // step, the particles are reordered in memory along rows of square bins of side `sort_bin`
  // (0: the largest bounding diameter), so that neighbours sit near each other in memory and
  // each thread works on its own region of the sample. Ids do not change.
  long sort_every() const { return sort_every_; }
  double sort_bin() const { return sort_bin_; }
  void set_sort(long every, double bin);
  void sort_particles();

  // Seconds between progress lines on the screen during long runs.
  double progress_interval() const { return progress_interval_; }
  void set_progress_interval(double seconds) { progress_interval_ = seconds; }
  // What a progress line says is left of a run of `steps` that has done `done` in `elapsed` s
  // (s; negative: unknown): the steps the stage still needs at its present pace
  // (Stage::steps_left) at the wall time per step so far, else the time so far scaled by the
  // fraction done.
  double time_left(const Stage* stage, long done, long steps, double elapsed) const;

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
  // The warning at a run's start for a fixed step above multi_contact_timestep().
  void warn_if_beyond_multi_contact_step() const;
  // What the log says of a run (run_report.cpp): the progress line of a long one, and the
  // LAMMPS-style loop time, performance and time per section at its end.
  void report_progress(const Stage* stage, long done, long steps, double elapsed) const;
  // The fraction of a run done, `done` of `steps` (the stage's own progress where it knows it).
  double progress_fraction(const Stage* stage, long done, long steps) const;
  void log_run_summary(const RunSummary& summary) const;

  Log* log_;
  // The model.
  double thickness_ = 1.0;
  ContactSettings contact_;
  std::vector<Shape> shapes_;
  std::vector<Material> materials_;
  // The state.
  Particles particles_;
  std::unique_ptr<Boundary> boundary_;
  Walls* walls_ = nullptr;  // boundary_ when it is four walls
  Laboratory lab_;
  ContactList contacts_;
  NeighborGrid grid_;
  Random rng_;
  long step_ = 0;
  double time_ = 0.0;
  double max_depth_ratio_allowed_ = 0.5;
  long sort_every_ = kDefaultSortEvery;
  double sort_bin_ = 0.0;
  double progress_interval_ = 5.0;
  double dt_fixed_ = 0.0;
  double dt_safety_ = 0.1;
  bool dt_auto_ = true;
  double dt_ = 0.0;  // step of the current run
  double max_depth_ratio_ = 0.0;
  // Per particle, the last step's kinetic energy relative to the imposed field where the kick
  // reversed and grew that motion, else 0 (ParticleTerms::reversed).
  std::vector<double> step_reversed_;
  UnstableStepGuard unstable_guard_;  // sim/motion_guard.hpp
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

#pragma once
// The Simulation owns the model (shapes, materials, contact law), the state (particles, walls,
// contacts, clock), and the components that act on it (the running stage and the writers), and
// runs the step loop. Commands call its API; it knows nothing of decks.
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
#include "sim/laboratory.hpp"
#include "sim/particle_pass.hpp"
#include "sim/pore_pressure.hpp"
#include "sim/work_split.hpp"
#include "util/random.hpp"
#include "util/section_timer.hpp"

namespace polydem {

class Log;

constexpr long kDefaultSortEvery = 1000;  // steps between storage sorts (LAMMPS's default)
// The automatic time step with pore water (Simulation::water_limited_timestep) is the smaller of
// two bounds. This fraction of the limit of each grain moving alone, 2 sqrt(m / (k + k_water)),
// k_water its own water stiffness through one implicit step (PoreNetwork::added_stiffness): the
// study's loose cylinder members run at it.
constexpr double kWaterStepFraction = 0.3;
// And this fraction of the explicit limit of all the grains coupled through the water,
// 2 / sqrt(w_c^2 + w_w^2) (largest_water_frequency_squared, fluid/pore_stiffness.hpp), which
// with stiff water belongs to a collective motion that a grain's own stiffness misses. Measured
// on consolidated samples of 12 to 1000 grains at Kw 2.2e10 and 2.2e11 (2026-12-17): no shear
// blew up at 0.5 of it, and on 300 and 1000 grains the pore pressures are those of a step five to
// ten times shorter within 0.6% of p' (on tens of grains they are not: kFewGrainsForStiffWater);
// at Kw 2.2e12 and 1e13 the lateral servo of the cylinder method feeds that motion and some
// shears blew up at 0.4 and 0.5, which is why `undrained` takes Kw up to kMaxWaterBulkModulus
// only (manual/validation.md).
constexpr double kCoupledStepFraction = 0.5;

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
  Vec2 gravity;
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
  // The force compute of the cylinder method (sim/pore_pressure.hpp); null without pore water.
  std::unique_ptr<PorePressure> pores;
  // Runs the pore network's pending step, if any (sim/pore_pressure.hpp), and sets the walls'
  // water forces from it: what every reader of the network between steps calls first. The run
  // loop calls it before due output, the storage sort and at the end of a run.
  void complete_pore_step();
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
  // With pore water (the cylinder method): the step dt shortened, where needed, to the smaller
  // of kWaterStepFraction of each grain's own limit 2 sqrt(m / (k + k_water)) (k_water its
  // stiffness through one implicit step, PoreNetwork::added_stiffness) and kCoupledStepFraction
  // of the explicit limit of the grains coupled through the water, 2 / sqrt(w_c^2 + w_w^2):
  // w_c = 2 / critical_timestep() the contacts' largest frequency, w_w^2 the largest eigenvalue
  // of the water's stiffness over the masses (largest_water_frequency_squared,
  // fluid/pore_stiffness.hpp; collective motions included: with stiff water they set the limit,
  // and a grain's own stiffness stops growing with Kw). Both depend on the step, so the step is
  // found by a few fixed-point iterations. Evaluated once, at the start of a cylinder shear, and
  // kept as PorePressure::step_limit, which bounds the automatic step from then on.
  // bound_at_dt (if given): the first iteration's water_step_bound(dt), for the log.
  double water_limited_timestep(double dt, double* bound_at_dt = nullptr) const;
  // The water's bound at step dt, whatever dt (infinity without water).
  double water_step_bound(double dt) const;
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

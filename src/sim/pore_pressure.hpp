#pragma once
// The pore pressure of the cylinder method as a force term of the step loop (sim/force_term.hpp):
// it owns the pore network (fluid/pore_network.hpp), adds the water's forces to every
// particle's kick, the water's force on the walls, and its stiffness to the time step, and
// follows the storage sort. It is in the Simulation's list of force terms from the start of a
// cylinder shear, through `shear resume` and restarts, until the drainage changes
// (sim/cylinder_shear.hpp decides when).
//
// In a step: the particle pass kicks each particle with its contact forces plus the pressure
// forces G^T u of the pressures u_n of the positions x_n; after the drift to x_{n+1}
// after_drift() records that the network must follow it, and the pending work (pair_phase)
// then updates the volumes (rate form), solves the pressures u_{n+1} (implicit,
// water-conserving), remeshes when due, and computes the forces of the next kick. The step loop
// runs it at the start of the next step's pair phase, on one thread while the others evaluate
// contacts (the pair loop reads positions only, the network reads positions, velocities and
// walls and writes its own state), so the forces of a step are known before its kick and the
// step stays one parallel region. It is the same computation whenever it runs (the walls'
// velocity over the drift is kept by after_drift(), since the servo sets the next one before it
// runs), so results depend neither on the thread count nor on when a reader made it run:
// anything that reads the network between steps (output, the storage sort, the end of a run)
// completes it first, and network() refuses to be read while a step is pending. The lateral
// servo of the cylinder method reads servo_reading(), the network at x_n, together with the
// contacts at x_n.
#include <array>
#include <limits>
#include <vector>

#include "boundary/walls.hpp"
#include "core/particles.hpp"
#include "core/shape.hpp"
#include "fluid/pore_network.hpp"
#include "sim/force_term.hpp"

namespace polydem {

class PorePressure : public ForceTerm {
public:
  static constexpr const char* kKind = "pore_water";
  PorePressure(const PoreNetworkSettings& settings, long remesh_every);
  // A network read back from a restart (its forces are computed from its state).
  PorePressure(PoreNetwork network, long remesh_every, const Particles& particles);

  // The first mesh at the current state, every pore at u0, the drains opened.
  void start(const Particles& particles, const std::vector<Shape>& shapes, const Walls& walls,
             const std::array<Drain, kWallCount>& drains);
  // ---- the force term's hooks (sim/force_term.hpp) ----
  // Throws when the particles are not those the network was made for.
  void prepare_step(const Simulation& sim) const override;
  bool pending() const override { return pending_; }
  // Runs the pending step with the particles as the drift left them and the walls at the
  // positions after_drift() saw (checked). Returns true when it remeshed.
  bool pair_phase(const Simulation& sim) override;
  // The forces of the next kick, by storage index (of the last completed step).
  void add_particle_forces(const Simulation& sim, long first, long last, Vec2* force,
                           double* torque) const override;
  // The water's force on each wall along its axis (N), of the last completed step.
  std::array<double, kWallCount> boundary_forces() const override { return wall_forces_; }
  // After the drift of a step (positions, outlines and walls at x_{n+1}): the network's step is
  // pending until pair_phase(). Records the walls' velocity and position.
  void after_drift(const Simulation& sim, double dt) override;
  // The step the water allows, fixed at the start of the shear (step_limit()).
  double timestep_bound() const override { return step_limit_; }
  // After Particles::permute(order); no step may be pending.
  void permute(const std::vector<int>& order) override;
  // The mesh is of the grains and walls it started with (or remeshed since, through the steps).
  bool made_for_the_geometry() const override { return true; }

  // What the cylinder method's lateral servo reads from the network: the storage-weighted mean
  // pressure (Pa, absolute) and the sealed water's stiffness against each wall (N/m) of the
  // last completed step. In a step the servo runs with a step pending: the reading is then that
  // of the positions of the step's contacts; at the start of a run, of the current positions,
  // at which the run's first forces are computed.
  struct ServoReading {
    double mean_pressure = 0.0;
    std::array<double, kWallCount> sealed_stiffness{};
  };
  const ServoReading& servo_reading() const { return reading_; }
  // Opens or closes a wall's reservoir (between runs: no step may be pending).
  void set_drain(int side, const Drain& drain);

  // The longest time step the water allows (s; infinity: no limit below the contacts' step),
  // fixed at the start of the shear (water_limited_timestep) and kept in restarts,
  // so that a resumed shear runs with the step of the uninterrupted one.
  double step_limit() const { return step_limit_; }
  void set_step_limit(double dt) { step_limit_ = dt; }

  std::size_t particle_count() const { return force_.size(); }
  // The pores of the current mesh (also while a step is pending).
  std::size_t pore_count() const { return network_.pore_count(); }
  long remesh_every() const { return remesh_every_; }
  // Since start (or the restart), for reports: remeshes, steps, the solver's corrections and
  // factorisations (fluid/pressure_solver.hpp).
  long remeshes() const { return remeshes_; }
  long steps() const { return steps_; }
  long corrections() const { return corrections_; }
  long factorisations() const { return factorisations_; }
  // The network after the last completed step; throws while a step is pending.
  const PoreNetwork& network() const;

private:
  // The pending step of the network (pair_phase), on the state as the drift left it.
  bool advance(const Particles& particles, const Walls& walls);
  void update_forces(std::size_t particle_count);

  PoreNetwork network_;
  long remesh_every_;
  long remeshes_ = 0, steps_ = 0, corrections_ = 0, factorisations_ = 0;
  double step_limit_ = std::numeric_limits<double>::infinity();
  std::vector<Vec2> force_;
  std::vector<double> torque_;
  std::array<double, kWallCount> wall_forces_{};
  // The pending step (defer).
  bool pending_ = false;
  double pending_dt_ = 0.0;
  std::array<double, kWallCount> pending_wall_velocity_{}, pending_wall_position_{};
  ServoReading reading_;
};

// The automatic time step with pore water (water_limited_timestep) is the smaller of two
// bounds. This fraction of the limit of each grain moving alone, 2 sqrt(m / (k + k_water)),
// k_water its own water stiffness through one implicit step (PoreNetwork::added_stiffness): the
// study's loose cylinder members run at it.
constexpr double kWaterStepFraction = 0.3;
// And this fraction of the explicit limit of all the grains coupled through the water,
// 2 / sqrt(w_c^2 + w_w^2) (largest_water_frequency_squared, fluid/pore_stiffness.hpp), which
// with stiff water belongs to a collective motion that a grain's own stiffness misses. Measured
// on consolidated samples of 12 to 1000 grains at Kw 2.2e10 and 2.2e11 (2026-12-17): no shear
// blew up at 0.5 of it, and on 300 and 1000 grains the pore pressures are those of a step five to
// ten times shorter within 0.6% of p' (on tens of grains too since the wetted outlines closed);
// at Kw 2.2e12 and 1e13 the lateral servo of the cylinder method feeds that motion and some
// shears blew up at 0.4 and 0.5, which is why `undrained` takes Kw up to kMaxWaterBulkModulus
// only (manual/validation.md).
constexpr double kCoupledStepFraction = 0.5;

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
double water_limited_timestep(const Simulation& sim, const PorePressure& water, double dt,
                              double* bound_at_dt = nullptr);
// The water's bound at step dt, whatever dt (infinity without particles).
double water_step_bound(const Simulation& sim, const PorePressure& water, double dt);

}  // namespace polydem

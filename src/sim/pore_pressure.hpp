#pragma once
// The pore pressure of the cylinder method as a force compute (in HOOMD-blue's sense) of the
// step loop: it owns the pore network (fluid/pore_network.hpp), adds the water's forces to every
// particle's kick, the water's force on the walls, and its stiffness to the time step, and
// follows the storage sort. It lives in the Simulation's one typed slot (Simulation::pores) from
// the start of a cylinder shear, through `shear resume` and restarts, until the drainage changes.
//
// In a step: the particle pass kicks each particle with its contact forces plus forces(), the
// pressure forces G^T u of the pressures u_n of the positions x_n; after the drift to x_{n+1}
// defer() records that the network must follow it, and complete() then updates the volumes
// (rate form), solves the pressures u_{n+1} (implicit, water-conserving), remeshes when due, and
// computes the forces of the next kick. The step loop runs complete() at the start of the next
// step's pair phase, on one thread while the others evaluate contacts (the pair loop reads
// positions only, the network reads positions, velocities and walls and writes its own state),
// so the forces of a step are known before its kick and the step stays one parallel region.
// complete() is the same computation whenever it runs (the walls' velocity over the drift is
// kept by defer(), since the servo sets the next one before it runs), so results depend neither
// on the thread count nor on when a reader made it run: anything that reads the network
// between steps (output, the storage sort, the end of a run) runs it first, and network()
// refuses to be read while a step is pending. The lateral servo of the cylinder method reads
// servo_reading(), the network at x_n, together with the contacts at x_n.
#include <array>
#include <limits>
#include <vector>

#include "boundary/walls.hpp"
#include "core/particles.hpp"
#include "core/shape.hpp"
#include "fluid/pore_network.hpp"
#include "sim/particle_pass.hpp"

namespace polydem {

class PorePressure {
public:
  PorePressure(const PoreNetworkSettings& settings, long remesh_every);
  // A network read back from a restart (its forces are computed from its state).
  PorePressure(PoreNetwork network, long remesh_every, const Particles& particles);

  // The first mesh at the current state, every pore at u0, the drains opened.
  void start(const Particles& particles, const std::vector<Shape>& shapes, const Walls& walls,
             const std::array<Drain, kWallCount>& drains);
  // After the drift of a step (positions, outlines and walls at x_{n+1}): the network's step is
  // pending until complete(). Records the walls' velocity and position.
  void defer(const Walls& walls, double dt);
  bool pending() const { return pending_; }
  // Runs the pending step (nothing when none is pending) with the particles as the drift left
  // them and the walls at the positions defer() saw (checked). Returns true when it remeshed.
  bool complete(const Particles& particles, const Walls& walls);
  // The forces of the next kick, by storage index. While a step is pending these are the arrays
  // complete() fills (their addresses stay the same).
  ExternalForces forces() const { return {force_.data(), torque_.data()}; }
  // The water's force on each wall along its axis (N), of the last completed step.
  const std::array<double, kWallCount>& wall_forces() const { return wall_forces_; }
  // After Particles::permute(order); no step may be pending.
  void permute(const std::vector<int>& order);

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
  // fixed at the start of the shear (Simulation::water_limited_timestep) and kept in restarts,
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

}  // namespace polydem

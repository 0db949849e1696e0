#pragma once
// The pore pressure of the cylinder method as a force compute (in HOOMD-blue's sense) of the
// step loop: it owns the pore network (fluid/pore_network.hpp), adds the water's forces to every
// particle's kick, the water's force on the walls, and its stiffness to the time step, and
// follows the storage sort. It lives in the Simulation's one typed slot (Simulation::pores) from
// the start of a cylinder shear, through `shear resume` and restarts, until the drainage changes.
//
// In a step: the particle pass kicks each particle with its contact forces plus forces(), the
// pressure forces G^T u of the pressures u_n of the positions x_n; after the drift to x_{n+1}
// after_drift() updates the volumes (rate form) and solves the pressures u_{n+1} (implicit,
// water-conserving), remeshes when due, and computes the forces of the next kick. So the forces
// of a step are known before its kick, and the step stays one parallel region.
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
  // After the drift of a step (positions, outlines and walls at x_{n+1}).
  void after_drift(const Particles& particles, const Walls& walls, double dt);
  // The forces of the next kick, by storage index.
  ExternalForces forces() const { return {force_.data(), torque_.data()}; }
  // The water's force on each wall along its axis (N).
  const std::array<double, kWallCount>& wall_forces() const { return wall_forces_; }
  // After Particles::permute(order).
  void permute(const std::vector<int>& order);
  // Opens or closes a wall's reservoir.
  void set_drain(int side, const Drain& drain) { network_.set_drain(side, drain); }

  // The longest time step the water allows (s; infinity: no limit below the contacts' step),
  // fixed at the start of the shear (Simulation::water_limited_timestep) and kept in restarts,
  // so that a resumed shear runs with the step of the uninterrupted one.
  double step_limit() const { return step_limit_; }
  void set_step_limit(double dt) { step_limit_ = dt; }

  std::size_t particle_count() const { return force_.size(); }
  long remesh_every() const { return remesh_every_; }
  // Since start (or the restart), for reports: remeshes, steps, the solver's corrections and
  // factorisations (fluid/pressure_solver.hpp).
  long remeshes() const { return remeshes_; }
  long steps() const { return steps_; }
  long corrections() const { return corrections_; }
  long factorisations() const { return factorisations_; }
  const PoreNetwork& network() const { return network_; }

private:
  void update_forces(std::size_t particle_count);

  PoreNetwork network_;
  long remesh_every_;
  long remeshes_ = 0, steps_ = 0, corrections_ = 0, factorisations_ = 0;
  double step_limit_ = std::numeric_limits<double>::infinity();
  std::vector<Vec2> force_;
  std::vector<double> torque_;
  std::array<double, kWallCount> wall_forces_{};
};

}  // namespace polydem

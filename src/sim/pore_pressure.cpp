#include "sim/pore_pressure.hpp"

#include <algorithm>
#include <utility>

#include "util/error.hpp"

namespace polydem {

PorePressure::PorePressure(const PoreNetworkSettings& settings, long remesh_every)
    : network_(settings), remesh_every_(remesh_every) {
  if (remesh_every_ < 1) throw Error("the remesh interval must be at least one step");
}

PorePressure::PorePressure(PoreNetwork network, long remesh_every, const Particles& particles)
    : network_(std::move(network)), remesh_every_(remesh_every) {
  if (remesh_every_ < 1) throw Error("the remesh interval must be at least one step");
  update_forces(particles.size());
}

void PorePressure::start(const Particles& particles, const std::vector<Shape>& shapes,
                         const Walls& walls, const std::array<Drain, kWallCount>& drains) {
  network_.start(particles, shapes, walls);
  for (int s = 0; s < kWallCount; ++s) network_.set_drain(s, drains[s]);
  remeshes_ = steps_ = corrections_ = factorisations_ = 0;
  pending_ = false;
  update_forces(particles.size());
}

void PorePressure::defer(const Walls& walls, double dt) {
  if (pending_) throw Error("internal: a pore network step deferred while one is pending");
  pending_ = true;
  pending_dt_ = dt;
  pending_wall_velocity_ = walls.velocity;
  pending_wall_position_ = walls.position;
}

bool PorePressure::complete(const Particles& particles, const Walls& walls) {
  if (!pending_) return false;
  // Between the drift and this, only wall velocities may change (the servo); a wall moved in
  // between would give volumes of positions that never were.
  if (walls.position != pending_wall_position_)
    throw Error("internal: the walls moved while a pore network step was pending");
  pending_ = false;
  const bool turned_over = network_.advance(particles, walls, pending_wall_velocity_, pending_dt_);
  ++steps_;
  corrections_ += network_.last_solve().iterations;
  if (network_.last_solve().factorised) ++factorisations_;
  const bool remesh = turned_over || network_.steps_since_remesh() >= remesh_every_;
  if (remesh) {
    network_.remesh(particles, walls);
    ++remeshes_;
  }
  update_forces(particles.size());
  return remesh;
}

const PoreNetwork& PorePressure::network() const {
  if (pending_) throw Error("internal: the pore network read while its step is pending");
  return network_;
}

// The arrays keep their addresses while their size does not change (forces() hands them out
// before the step that fills them).
void PorePressure::update_forces(std::size_t particle_count) {
  force_.resize(particle_count);
  torque_.resize(particle_count);
  std::fill(force_.begin(), force_.end(), Vec2{});
  std::fill(torque_.begin(), torque_.end(), 0.0);
  // With the servo's reading of this state, here (in the pair phase, next to the contacts of
  // the same positions) rather than in the serial part of the step.
  const PoreNetwork::Loads loads = network_.add_loads(force_.data(), torque_.data());
  wall_forces_ = loads.wall;
  reading_ = ServoReading{loads.mean_pressure, loads.sealed_stiffness};
}

void PorePressure::set_drain(int side, const Drain& drain) {
  if (pending_) throw Error("internal: a drain changed while a pore network step is pending");
  network_.set_drain(side, drain);
}

void PorePressure::permute(const std::vector<int>& order) {
  if (pending_) throw Error("internal: the particles sorted while a pore network step is pending");
  network_.permute_particles(order);
  update_forces(order.size());
}

}  // namespace polydem

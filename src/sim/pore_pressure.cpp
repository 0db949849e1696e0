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
  update_forces(particles.size());
}

void PorePressure::after_drift(const Particles& particles, const Walls& walls, double dt) {
  const bool turned_over = network_.advance(particles, walls, dt);
  ++steps_;
  corrections_ += network_.last_solve().iterations;
  if (network_.last_solve().factorised) ++factorisations_;
  if (turned_over || network_.steps_since_remesh() >= remesh_every_) {
    network_.remesh(particles, walls);
    ++remeshes_;
  }
  update_forces(particles.size());
}

void PorePressure::update_forces(std::size_t particle_count) {
  force_.assign(particle_count, Vec2{});
  torque_.assign(particle_count, 0.0);
  network_.add_particle_forces(force_.data(), torque_.data());
  wall_forces_ = network_.wall_forces();
}

void PorePressure::permute(const std::vector<int>& order) {
  network_.permute_particles(order);
  update_forces(order.size());
}

}  // namespace polydem

#include "sim/pore_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "fluid/pore_stiffness.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem {

PorePressure::PorePressure(const PoreNetworkSettings& settings, long remesh_every)
    : ForceTerm(kKind), network_(settings), remesh_every_(remesh_every) {
  if (remesh_every_ < 1) throw Error("the remesh interval must be at least one step");
}

PorePressure::PorePressure(PoreNetwork network, long remesh_every, const Particles& particles)
    : ForceTerm(kKind), network_(std::move(network)), remesh_every_(remesh_every) {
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

void PorePressure::prepare_step(const Simulation& sim) const {
  if (particle_count() != sim.particles().size())
    throw Error("the pore network was made for " + std::to_string(particle_count()) +
                " particles, not " + std::to_string(sim.particles().size()) +
                ": particles added or deleted after a cylinder shear need a new one (consolidate "
                "or shear again)");
}

void PorePressure::add_particle_forces(const Simulation& /*sim*/, long first, long last,
                                       Vec2* force, double* torque) const {
  for (long i = first; i < last; ++i) {
    force[i] += force_[i];
    torque[i] += torque_[i];
  }
}

void PorePressure::after_drift(const Simulation& sim, double dt) {
  const Walls& walls = sim.walls();
  if (pending_) throw Error("internal: a pore network step deferred while one is pending");
  pending_ = true;
  pending_dt_ = dt;
  pending_wall_velocity_ = walls.velocity;
  pending_wall_position_ = walls.position;
}

bool PorePressure::pair_phase(const Simulation& sim) {
  return advance(sim.particles(), sim.walls());
}

bool PorePressure::advance(const Particles& particles, const Walls& walls) {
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

// ---------------------------------------------------------------- the water's time step

// The water's stiffness through one implicit step of length dt falls as dt grows (more water
// flows away within the step), so the limit is a fixed point: start from the contacts' step and
// shorten it until it is within the water's limit for itself.
double water_step_bound(const Simulation& sim, const PorePressure& water, double dt) {
  double limit = std::numeric_limits<double>::infinity();
  const Particles& particles = sim.particles();
  if (particles.empty() || !(dt > 0.0)) return limit;
  // Each grain moving alone (its own water stiffness, the per-pore estimate).
  std::vector<double> translation, rotation;
  water.network().added_stiffness(dt, translation, rotation);
  for (std::size_t i = 0; i < particles.size() && i < translation.size(); ++i) {
    const Material& m = sim.materials()[particles.material[i]];
    const Shape& s = sim.shapes()[particles.shape[i]];
    const double k =
        std::max(effective_normal_stiffness(sim.contact(), m.kn, 2.0 * s.radius), m.ks);
    const double r = s.radius;
    if (translation[i] > 0.0)
      limit = std::min(limit, 2.0 * std::sqrt(particles.mass[i] / (k + translation[i])));
    if (rotation[i] > 0.0)
      limit = std::min(limit, 2.0 * std::sqrt(particles.inertia[i] / (k * r * r + rotation[i])));
  }
  // All the grains together: the contacts' largest squared frequency, (2 / critical step)^2, and
  // the water's, collective motions included, add up to at most the coupled system's (Weyl).
  const double critical = sim.critical_timestep();
  const double contacts = critical > 0.0 ? 4.0 / (critical * critical) : 0.0;
  const double water_frequency =
      largest_water_frequency_squared(water.network(), dt, particles.mass, particles.inertia);
  const double coupled = contacts + water_frequency > 0.0
                             ? 2.0 / std::sqrt(contacts + water_frequency)
                             : std::numeric_limits<double>::infinity();
  return std::min(kWaterStepFraction * limit, kCoupledStepFraction * coupled);
}

double water_limited_timestep(const Simulation& sim, const PorePressure& water, double dt,
                              double* bound_at_dt) {
  if (bound_at_dt) *bound_at_dt = std::numeric_limits<double>::infinity();
  if (sim.particles().empty() || !(dt > 0.0)) return dt;
  for (int iteration = 0; iteration < 8; ++iteration) {
    const double allowed = water_step_bound(sim, water, dt);
    if (iteration == 0 && bound_at_dt) *bound_at_dt = allowed;
    if (allowed >= dt * (1.0 - 1e-3)) return dt;
    dt = allowed;
  }
  return dt;
}

}  // namespace polydem

// PoreNetwork::state and from_state: the network for a restart, particles referred to by id so
// that the storage order of the file does not matter.
#include <algorithm>

#include "fluid/pore_network.hpp"
#include "util/error.hpp"

namespace polydem {

PoreNetwork::State PoreNetwork::state(const Particles& particles) const {
  State s;
  s.settings = settings_;
  for (const MeshVertex& v : mesh_.vertices)
    s.vertex_particle_id.push_back(
        v.particle >= 0 ? particles.id[static_cast<std::size_t>(v.particle)] : 0);
  s.vertices = mesh_.vertices;
  s.triangles = mesh_.triangles;
  s.wall_segments = mesh_.wall_segments;
  s.spacing = mesh_.spacing;
  s.row_begin = gradient_.row_begin;
  for (int p : gradient_.particle)
    s.row_particle_id.push_back(particles.id[static_cast<std::size_t>(p)]);
  s.d_position = gradient_.d_position;
  s.d_angle = gradient_.d_angle;
  s.wall_begin = gradient_.wall_begin;
  s.wall_side = gradient_.wall_side;
  s.d_wall = gradient_.d_wall;
  s.floor = floor_;
  s.pipe_conductance = pipe_conductance_;
  s.face_conductance = face_conductance_;
  s.volume = volume_;
  s.pressure = pressure_;
  s.vapour = vapour_;
  s.drains = drains_;
  s.drain_flow = drain_flow_;
  s.drained_volume = drained_volume_;
  s.steps_since_remesh = steps_since_remesh_;
  // A factor that the next step renews anyway (after a remesh) is not saved: the continued run
  // must renew it at the same step.
  if (solver_.has_factor()) {
    s.factor_volumes = solver_.factor_volumes();
    s.factor_held = solver_.factor_held();
  }
  s.factor_kw = solver_.factor_kw();
  s.factor_dt = solver_.factor_dt();
  s.solver_increment = solver_.last_increment();
  s.drift_walls = wall_drift_.walls_at_reset;
  s.drift_corner_pore = wall_drift_.corner_pore;
  s.drift_corner_applied = wall_drift_.corner_applied;
  return s;
}

PoreNetwork PoreNetwork::from_state(const State& s, const Particles& particles,
                                    const Walls& walls) {
  const std::size_t pores = s.triangles.size();
  const bool consistent =
      s.vertices.size() == s.vertex_particle_id.size() && s.row_begin.size() == pores + 1 &&
      s.wall_begin.size() == pores + 1 && s.row_particle_id.size() == s.d_position.size() &&
      s.d_angle.size() == s.d_position.size() && s.wall_side.size() == s.d_wall.size() &&
      s.floor.size() == pores && s.volume.size() == pores && s.pressure.size() == pores &&
      (s.factor_volumes.empty() || s.factor_volumes.size() == pores) &&
      static_cast<std::size_t>(s.row_begin.back()) == s.d_position.size() &&
      static_cast<std::size_t>(s.wall_begin.back()) == s.d_wall.size();
  if (!consistent) throw Error("pore network state: inconsistent array sizes");
  const std::vector<int> index_of_id = particles.index_of_id();
  auto index = [&](int id) {
    if (id < 1 || static_cast<std::size_t>(id) > index_of_id.size())
      throw Error("pore network state: particle id " + std::to_string(id) + " does not exist");
    return index_of_id[static_cast<std::size_t>(id - 1)];
  };
  PoreNetwork net(s.settings);
  net.mesh_.vertices = s.vertices;
  for (std::size_t k = 0; k < s.vertices.size(); ++k)
    net.mesh_.vertices[k].particle =
        s.vertex_particle_id[k] > 0 ? index(s.vertex_particle_id[k]) : -1;
  net.mesh_.triangles = s.triangles;
  for (const auto& t : s.triangles)
    for (int v : t)
      if (v < 0 || static_cast<std::size_t>(v) >= s.vertices.size())
        throw Error("pore network state: triangle vertex out of range");
  net.mesh_.wall_segments = s.wall_segments;
  net.mesh_.spacing = s.spacing;
  connect_mesh(net.mesh_);
  net.guard_ = turnover_guard(net.mesh_, net.vertex_positions(particles, walls));
  if (s.pipe_conductance.size() != net.mesh_.pipes.size() ||
      s.face_conductance.size() != net.mesh_.wall_faces.size())
    throw Error("pore network state: conductances do not match the mesh");
  VolumeGradient g;
  g.row_begin = s.row_begin;
  g.particle.clear();
  for (int id : s.row_particle_id) g.particle.push_back(index(id));
  g.d_position = s.d_position;
  g.d_angle = s.d_angle;
  g.wall_begin = s.wall_begin;
  g.wall_side = s.wall_side;
  g.d_wall = s.d_wall;
  index_wall_entries(g);
  net.set_gradient(std::move(g), particles.size());
  net.floor_ = s.floor;
  net.pipe_conductance_ = s.pipe_conductance;
  net.face_conductance_ = s.face_conductance;
  net.volume_ = s.volume;
  net.pressure_ = s.pressure;
  if (s.settings.cavitates() != (s.vapour.size() == pores))
    throw Error("pore network state: one vapour volume per pore with cavitation, none without");
  net.vapour_ = s.vapour;
  net.drains_ = s.drains;
  net.drain_flow_ = s.drain_flow;
  net.drained_volume_ = s.drained_volume;
  net.steps_since_remesh_ = s.steps_since_remesh;
  net.set_storage();
  net.set_links();
  WallDrift& drift = net.wall_drift_;
  drift.thickness = s.settings.thickness;
  drift.walls_at_reset = s.drift_walls;
  drift.corner_pore = s.drift_corner_pore;
  drift.corner_applied = s.drift_corner_applied;
  if (!s.solver_increment.empty()) net.solver_.restore_increment(s.solver_increment);
  if (!s.factor_volumes.empty()) {
    net.solver_.restore_factor(s.factor_volumes, s.factor_kw, s.factor_dt);
    if (!s.factor_held.empty() && s.factor_held.size() != pores)
      throw Error("pore network state: one held flag per pore for the factor");
    net.solver_.restore_factor_held(s.factor_held);
  }
  return net;
}

}  // namespace polydem

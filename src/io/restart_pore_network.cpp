// Restart section /pore_network: the pore network of a cylinder shear (sim/pore_pressure.hpp,
// fluid/pore_network.hpp PoreNetwork::State), so that `shear resume` after `read_restart`
// continues it bit-identically. Added through the extension API, optional: a file without it (or
// with `present` = 0) has no network. Particles are referred to by id, so the storage order of
// the file does not matter. Layout in manual/formats.md.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "io/restart_checks.hpp"
#include "io/restart_state_sections.hpp"
#include "sim/pore_pressure.hpp"
#include "sim/simulation.hpp"
#include "sim/value_checks.hpp"

namespace polydem {

namespace {

// The pores' geometry the file's volumes and gradient belong to: 2 since 2026-12-25, every
// grain's part beyond a wall counted in its wall pores (fluid/pore_geometry.hpp). Files without
// it counted only the part inside the walls: their volumes and gradient cannot be continued.
constexpr std::int64_t kPoreGeometryVersion = 2;

template <typename T>
std::vector<std::int64_t> widen(const std::vector<T>& values) {
  return {values.begin(), values.end()};
}

std::vector<double> flatten(const std::vector<Vec2>& v) {
  std::vector<double> out;
  out.reserve(2 * v.size());
  for (const Vec2& x : v) {
    out.push_back(x.x);
    out.push_back(x.y);
  }
  return out;
}

template <std::size_t N>
std::vector<double> as_doubles(const std::array<double, N>& a) {
  return {a.begin(), a.end()};
}

// A dataset that may be empty: written only when it has rows, its row count in an attribute.
void write_optional(const RestartGroup& g, const std::string& name, const std::vector<double>& v,
                    std::size_t columns, const std::string& units) {
  g.set_integer(name + "_rows", static_cast<std::int64_t>(v.size() / columns));
  if (!v.empty()) g.write_doubles(name, v, columns, units);
}

std::vector<double> read_optional(const RestartGroup& g, const std::string& name,
                                  std::size_t columns) {
  const std::int64_t rows = g.get_integer(name + "_rows");
  if (rows < 0) g.fail(name + "_rows", "negative row count");
  if (rows == 0) return {};
  return g.read_doubles(name, columns, static_cast<std::size_t>(rows));
}

void write_pore_network(const Simulation& sim, const RestartGroup& g) {
  const PorePressure* water = sim.find_force<PorePressure>();
  g.set_integer("present", water ? 1 : 0);
  if (!water) return;
  g.set_integer("geometry", kPoreGeometryVersion);
  const PoreNetwork::State s = water->network().state(sim.particles());
  const PoreNetworkSettings& c = s.settings;
  g.set_doubles("settings", {c.kw, c.viscosity, c.diameter, c.u0, c.thickness, c.spacing,
                             c.tolerance, static_cast<double>(c.refactor_iterations)});
  g.set_string("solver", c.solver == SolverKind::kCholesky ? "cholesky" : "kept_factor");
  // Added with the throat model; absent: uniform pipes (files of the default stay as they were).
  if (c.pipes != PipeModel::kUniform) g.set_string("pipes", pipe_model_name(c.pipes));
  g.set_integer("remesh_every", water->remesh_every());
  const double limit = water->step_limit();
  g.set_double("step_limit", std::isfinite(limit) ? limit : 0.0);  // 0: no limit
  g.set_integer("steps_since_remesh", s.steps_since_remesh);
  g.set_double("spacing", s.spacing);
  g.set_doubles("wall_segments",
                {static_cast<double>(s.wall_segments[0]), static_cast<double>(s.wall_segments[1]),
                 static_cast<double>(s.wall_segments[2]), static_cast<double>(s.wall_segments[3])});
  std::vector<double> drains;
  for (const Drain& d : s.drains) {
    drains.push_back(d.open ? 1.0 : 0.0);
    drains.push_back(d.pressure);
  }
  g.set_doubles("drains", drains);
  g.set_doubles("drain_flow", as_doubles(s.drain_flow));
  g.set_doubles("drained_volume", as_doubles(s.drained_volume));
  g.set_doubles("drift_walls", as_doubles(s.drift_walls));
  g.set_doubles(
      "drift_corner_pore",
      {static_cast<double>(s.drift_corner_pore[0]), static_cast<double>(s.drift_corner_pore[1]),
       static_cast<double>(s.drift_corner_pore[2]), static_cast<double>(s.drift_corner_pore[3])});
  g.set_doubles("drift_corner_applied", as_doubles(s.drift_corner_applied));
  g.set_doubles("factor", {s.factor_kw, s.factor_dt});

  // Mesh vertices.
  std::vector<double> wx, wy;
  std::vector<std::int64_t> walls, keys;
  for (const MeshVertex& v : s.vertices) {
    wx.insert(wx.end(), v.wx.begin(), v.wx.end());
    wy.insert(wy.end(), v.wy.begin(), v.wy.end());
    walls.push_back(static_cast<std::int64_t>(v.walls));
    keys.push_back(v.key);
  }
  g.write_integers("vertex_particle_id", widen(s.vertex_particle_id));
  g.write_doubles("vertex_wx", wx, kWallCount, "");
  g.write_doubles("vertex_wy", wy, kWallCount, "");
  g.write_integers("vertex_walls", walls);
  g.write_integers("vertex_key", keys);
  std::vector<std::int64_t> triangles;
  for (const auto& t : s.triangles) triangles.insert(triangles.end(), t.begin(), t.end());
  g.write_integers("triangles", triangles, 3);

  // Volume gradient.
  g.write_integers("row_begin", widen(s.row_begin));
  g.write_integers("row_particle_id", widen(s.row_particle_id));
  g.write_doubles("d_position", flatten(s.d_position), 2, "m");
  g.write_doubles("d_angle", s.d_angle, 1, "m^3/rad");
  g.write_integers("wall_begin", widen(s.wall_begin));
  write_optional(g, "d_wall", s.d_wall, 1, "m^2");
  if (!s.wall_side.empty()) g.write_integers("wall_side", widen(s.wall_side));

  // Pores and pipes.
  g.write_doubles("floor", s.floor, 1, "m^3");
  write_optional(g, "pipe_conductance", s.pipe_conductance, 1, "m^3/(Pa s)");
  write_optional(g, "face_conductance", s.face_conductance, 1, "m^3/(Pa s)");
  g.write_doubles("volume", s.volume, 1, "m^3");
  g.write_doubles("pressure", s.pressure, 1, "Pa");
  if (c.cavitates()) {
    g.set_double("vapour_pressure", c.vapour_pressure);
    g.write_doubles("vapour", s.vapour, 1, "m^3");
  }
  write_optional(g, "factor_volumes", s.factor_volumes, 1, "m^3");
  if (c.cavitates()) {
    // The pores the factor holds at PV: part of the factor, for a bit-identical continuation.
    std::vector<std::int64_t> held(s.factor_held.begin(), s.factor_held.end());
    if (!held.empty()) g.write_integers("factor_held", held);
  }
  write_optional(g, "solver_increment", s.solver_increment, 1, "Pa");
}

template <typename T>
std::vector<int> to_int(const RestartGroup& g, const std::string& name, const std::vector<T>& v,
                        std::int64_t lo, std::int64_t hi) {
  std::vector<int> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    // In double first: a NaN or a huge double does not convert to an integer.
    const double x = static_cast<double>(v[i]);
    if (!(x >= static_cast<double>(lo) && x <= static_cast<double>(hi)) || x != std::floor(x))
      g.fail(name, "row " + std::to_string(i + 1) + ": " + value_text(x) +
                       " is not a whole number in [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "]");
    out.push_back(static_cast<int>(x));
  }
  return out;
}

// An index array that starts at 0, never decreases and ends at `total`.
void require_offsets(const RestartGroup& g, const std::string& name, const std::vector<int>& v,
                     std::size_t total) {
  if (v.empty() || v.front() != 0 || static_cast<std::size_t>(v.back()) != total)
    g.fail(name, "offsets must run from 0 to " + std::to_string(total));
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i] < v[i - 1]) g.fail(name, "offsets must not decrease");
}

// Particle centroids (id > 0) lie on no wall and carry their id as key; wall points (id 0) lie
// on a wall, carry a negative key, and are as many as the wall segments make (corners shared).
void check_vertices(const RestartGroup& g, const PoreNetwork::State& s) {
  std::size_t wall_points = 0;
  for (std::size_t v = 0; v < s.vertices.size(); ++v) {
    const bool wall_point = s.vertex_particle_id[v] == 0;
    wall_points += wall_point ? 1 : 0;
    if (wall_point != (s.vertices[v].walls != 0))
      g.fail("vertex_walls",
             "vertex " + std::to_string(v + 1) +
                 ": a wall point (particle id 0) lies on a wall, a centroid on none");
    if (wall_point ? s.vertices[v].key >= 0 : s.vertices[v].key != s.vertex_particle_id[v])
      g.fail("vertex_key", "vertex " + std::to_string(v + 1) +
                               ": the key is the particle id, or negative for a wall point");
  }
  std::size_t expected = 0;
  for (int n : s.wall_segments) expected += static_cast<std::size_t>(n);
  if (wall_points != expected)
    g.fail("wall_segments", "the walls' " + std::to_string(expected) + " segments make as many " +
                                "wall points, the mesh has " + std::to_string(wall_points));
}

RestartInstall read_pore_network(const RestartGroup& g) {
  const std::int64_t present = g.get_integer("present");
  if (present != 0 && present != 1) g.fail("present", "must be 0 or 1");
  if (present == 0) return [](Simulation& sim) { sim.remove_force(PorePressure::kKind); };
  if (!g.has_attribute("geometry") || g.get_integer("geometry") != kPoreGeometryVersion)
    g.fail("geometry",
           "this pore network was saved by a polydem whose pores counted only the part of a grain "
           "inside the walls (before 2026-12-25), so that a uniform pressure pushed wall-cut "
           "grains into the walls; its volumes cannot be continued: start the cylinder shear "
           "again from the consolidated sample (its restart reads as before)");
  const RestartGroup particles = g.root().group("particles");
  const std::int64_t n_particles = static_cast<std::int64_t>(particles.rows("position"));
  constexpr std::int64_t kMaxIndex = 1'000'000'000;

  PoreNetwork::State s;
  const std::vector<double> c = g.get_doubles("settings", 8);
  require_finite(g, "settings", c);
  s.settings.kw = c[0];
  s.settings.viscosity = c[1];
  s.settings.diameter = c[2];
  s.settings.u0 = c[3];
  s.settings.thickness = c[4];
  s.settings.spacing = c[5];
  s.settings.tolerance = c[6];
  check_water_settings(g, "settings", s.settings);
  if (!(c[4] > 0.0) || !(c[6] > 0.0) || !(c[7] >= 0.0) || c[7] > 1e6)
    g.fail("settings",
           "thickness and tolerance must be positive and the refactor count from 0 "
           "to 1e6");
  s.settings.refactor_iterations = static_cast<int>(c[7]);
  const std::string solver = g.get_string("solver");
  if (solver == "cholesky")
    s.settings.solver = SolverKind::kCholesky;
  else if (solver == "kept_factor" || solver == "conjugate_gradient")  // the name until 2026-12
    s.settings.solver = SolverKind::kKeptFactor;
  else
    g.fail("solver", "unknown solver '" + solver + "'");
  if (g.has_attribute("pipes")) s.settings.pipes = read_pipe_model(g, "pipes");
  const std::int64_t remesh_every = g.get_integer("remesh_every");
  if (remesh_every < 1) g.fail("remesh_every", "must be at least 1");
  double step_limit = g.get_double("step_limit");
  if (step_limit == 0.0)
    step_limit = std::numeric_limits<double>::infinity();
  else if (!(step_limit > 0.0) || !std::isfinite(step_limit))
    g.fail("step_limit", "must be positive (or 0 for no limit)");
  s.steps_since_remesh = static_cast<long>(g.get_integer("steps_since_remesh"));
  if (s.steps_since_remesh < 0) g.fail("steps_since_remesh", "must not be negative");
  s.spacing = g.get_double("spacing");
  if (!(s.spacing > 0.0) || !std::isfinite(s.spacing)) g.fail("spacing", "must be positive");
  const std::vector<int> segments =
      to_int(g, "wall_segments", g.get_doubles("wall_segments", kWallCount), 1, kMaxIndex);
  for (int k = 0; k < kWallCount; ++k) s.wall_segments[k] = segments[k];
  const std::vector<double> drains = g.get_doubles("drains", 2 * kWallCount);
  require_finite(g, "drains", drains);
  for (int k = 0; k < kWallCount; ++k) {
    if (drains[2 * k] != 0.0 && drains[2 * k] != 1.0)
      g.fail("drains", "a wall's open flag must be 0 or 1");
    s.drains[k] = {drains[2 * k] != 0.0, drains[2 * k + 1]};
  }
  auto read_array = [&](const std::string& name, std::array<double, kWallCount>& out) {
    const std::vector<double> v = g.get_doubles(name, kWallCount);
    require_finite(g, name, v);
    for (int k = 0; k < kWallCount; ++k) out[k] = v[k];
  };
  read_array("drain_flow", s.drain_flow);
  read_array("drained_volume", s.drained_volume);
  read_array("drift_walls", s.drift_walls);
  read_array("drift_corner_applied", s.drift_corner_applied);
  const std::vector<double> factor = g.get_doubles("factor", 2);
  require_finite(g, "factor", factor);
  s.factor_kw = factor[0];
  s.factor_dt = factor[1];

  // Mesh.
  const std::size_t n_vertices = g.rows("vertex_particle_id");
  s.vertex_particle_id =
      to_int(g, "vertex_particle_id", g.read_integers("vertex_particle_id", 1, n_vertices), 0,
             n_particles);
  const std::vector<double> wx = g.read_doubles("vertex_wx", kWallCount, n_vertices);
  const std::vector<double> wy = g.read_doubles("vertex_wy", kWallCount, n_vertices);
  require_finite(g, "vertex_wx", wx);
  require_finite(g, "vertex_wy", wy);
  const std::vector<std::int64_t> walls = g.read_integers("vertex_walls", 1, n_vertices);
  const std::vector<std::int64_t> keys = g.read_integers("vertex_key", 1, n_vertices);
  s.vertices.resize(n_vertices);
  for (std::size_t v = 0; v < n_vertices; ++v) {
    for (int k = 0; k < kWallCount; ++k) {
      s.vertices[v].wx[k] = wx[v * kWallCount + k];
      s.vertices[v].wy[k] = wy[v * kWallCount + k];
    }
    if (walls[v] < 0 || walls[v] >= (1 << kWallCount)) g.fail("vertex_walls", "bad wall bits");
    s.vertices[v].walls = static_cast<unsigned>(walls[v]);
    s.vertices[v].key = keys[v];
  }
  check_vertices(g, s);
  const std::size_t n_pores = g.rows("triangles");
  if (n_pores == 0) g.fail("triangles", "a pore network has at least one pore");
  const std::vector<int> tri = to_int(g, "triangles", g.read_integers("triangles", 3, n_pores), 0,
                                      static_cast<std::int64_t>(n_vertices) - 1);
  s.triangles.resize(n_pores);
  for (std::size_t i = 0; i < n_pores; ++i)
    s.triangles[i] = {tri[3 * i], tri[3 * i + 1], tri[3 * i + 2]};
  const std::vector<int> corner_pore =
      to_int(g, "drift_corner_pore", g.get_doubles("drift_corner_pore", 4), -1,
             static_cast<std::int64_t>(n_pores) - 1);
  for (int k = 0; k < 4; ++k) s.drift_corner_pore[k] = corner_pore[k];

  // Gradient.
  s.row_begin = to_int(g, "row_begin", g.read_integers("row_begin", 1, n_pores + 1), 0, kMaxIndex);
  const std::size_t n_rows = g.rows("row_particle_id");
  require_offsets(g, "row_begin", s.row_begin, n_rows);
  s.row_particle_id =
      to_int(g, "row_particle_id", g.read_integers("row_particle_id", 1, n_rows), 1, n_particles);
  const std::vector<double> dp = g.read_doubles("d_position", 2, n_rows);
  require_finite(g, "d_position", dp);
  for (std::size_t k = 0; k < n_rows; ++k) s.d_position.push_back({dp[2 * k], dp[2 * k + 1]});
  s.d_angle = g.read_doubles("d_angle", 1, n_rows);
  require_finite(g, "d_angle", s.d_angle);
  s.wall_begin =
      to_int(g, "wall_begin", g.read_integers("wall_begin", 1, n_pores + 1), 0, kMaxIndex);
  s.d_wall = read_optional(g, "d_wall", 1);
  require_finite(g, "d_wall", s.d_wall);
  require_offsets(g, "wall_begin", s.wall_begin, s.d_wall.size());
  if (!s.d_wall.empty())
    s.wall_side =
        to_int(g, "wall_side", g.read_integers("wall_side", 1, s.d_wall.size()), 0, kWallCount - 1);

  // Pores.
  auto pore_values = [&](const std::string& name) {
    std::vector<double> v = g.read_doubles(name, 1, n_pores);
    require_finite(g, name, v);
    return v;
  };
  s.floor = pore_values("floor");
  for (double f : s.floor)
    if (!(f > 0.0)) g.fail("floor", "storage floors must be positive");
  s.volume = pore_values("volume");
  s.pressure = pore_values("pressure");
  // Cavitation (absent: none): the vapour pressure, and each pore's vapour, none negative.
  if (g.has_attribute("vapour_pressure")) {
    s.settings.vapour_pressure = g.get_double("vapour_pressure");
    const std::string problem = cavitation_problem(s.settings);
    if (!problem.empty())
      g.fail("vapour_pressure", problem + " (got " + value_text(s.settings.vapour_pressure) + ")");
    s.vapour = pore_values("vapour");
    for (double phi : s.vapour)
      if (!(phi >= 0.0)) g.fail("vapour", "a pore's vapour volume must be 0 or positive");
  }
  s.pipe_conductance = read_optional(g, "pipe_conductance", 1);
  s.face_conductance = read_optional(g, "face_conductance", 1);
  for (const char* name : {"pipe_conductance", "face_conductance"})
    for (double x : name[0] == 'p' ? s.pipe_conductance : s.face_conductance)
      if (!(x > 0.0) || !std::isfinite(x)) g.fail(name, "conductances must be positive");
  s.factor_volumes = read_optional(g, "factor_volumes", 1);
  if (g.has("factor_held")) {
    const std::vector<std::int64_t> held = g.read_integers("factor_held", 1, n_pores);
    for (std::int64_t h : held) {
      if (h != 0 && h != 1) g.fail("factor_held", "must be 0 or 1");
      s.factor_held.push_back(static_cast<char>(h));
    }
  }
  require_finite(g, "factor_volumes", s.factor_volumes);
  if (!s.factor_volumes.empty() && s.factor_volumes.size() != n_pores)
    g.fail("factor_volumes", "one value per pore");
  // The factor is remade from these on reading: storages S = max(V, floor) > 0, kw > 0, dt > 0.
  for (double v : s.factor_volumes)
    if (!(v > 0.0)) g.fail("factor_volumes", "the storages of the factor must be positive");
  if (!s.factor_volumes.empty() && !(s.factor_kw > 0.0 && s.factor_dt > 0.0))
    g.fail("factor", "the factor's kw and time step must be positive");
  s.solver_increment = read_optional(g, "solver_increment", 1);
  require_finite(g, "solver_increment", s.solver_increment);
  if (!s.solver_increment.empty() && s.solver_increment.size() != n_pores)
    g.fail("solver_increment", "one value per pore");

  // The pipes and wall faces follow from the triangles: their conductances must match them.
  {
    PoreMesh mesh;
    mesh.vertices = s.vertices;
    mesh.triangles = s.triangles;
    connect_mesh(mesh);
    if (s.pipe_conductance.size() != mesh.pipes.size())
      g.fail("pipe_conductance", "one value per interior edge of the triangles (" +
                                     std::to_string(mesh.pipes.size()) + ")");
    if (s.face_conductance.size() != mesh.wall_faces.size())
      g.fail("face_conductance", "one value per wall face of the triangles (" +
                                     std::to_string(mesh.wall_faces.size()) + ")");
  }
  return [s = std::move(s), remesh_every, step_limit](Simulation& sim) {
    // Every size, index and id that from_state checks was checked above against this file
    // (ids against its particles, which are installed before this section).
    auto water =
        std::make_unique<PorePressure>(PoreNetwork::from_state(s, sim.particles(), sim.walls()),
                                       static_cast<long>(remesh_every), sim.particles());
    water->set_step_limit(step_limit);
    sim.add_force(std::move(water));
  };
}

}  // namespace

RestartSection pore_network_restart_section() {
  return {"pore_network", false, write_pore_network, read_pore_network,
          [](Simulation& sim) { sim.remove_force(PorePressure::kKind); }};
}

}  // namespace polydem

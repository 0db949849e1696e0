#include "fluid/pore_network.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "fluid/pore_forces.hpp"
#include "util/error.hpp"

namespace polydem {

std::string range_text(const SettingRange& range) {
  std::ostringstream os;
  os << range.name << " (" << range.what << ") must be in [" << range.lo << ", " << range.hi << "]";
  return os.str();
}

const SettingRange* water_setting_out_of_range(const PoreNetworkSettings& s, double* value) {
  const std::pair<const SettingRange*, double> settings[] = {{&kWaterBulkModulusRange, s.kw},
                                                             {&kViscosityRange, s.viscosity},
                                                             {&kPipeDiameterRange, s.diameter},
                                                             {&kPorePressureRange, s.u0}};
  for (const auto& [range, v] : settings) {
    if (range->holds(v)) continue;
    if (value) *value = v;
    return range;
  }
  return nullptr;
}

std::string cavitation_problem(const PoreNetworkSettings& s) {
  if (!s.cavitates() && s.vapour_pressure == -std::numeric_limits<double>::infinity()) return "";
  std::ostringstream os;
  if (!kPorePressureRange.holds(s.vapour_pressure)) {
    os << "cavitation PV (the vapour pressure, Pa) must be in [" << kPorePressureRange.lo << ", "
       << kPorePressureRange.hi << "]";
    return os.str();
  }
  if (!(s.vapour_pressure < s.u0)) {
    os << "cavitation PV (the vapour pressure, " << s.vapour_pressure << " Pa) must be below u0 ("
       << s.u0 << " Pa): the water starts liquid";
    return os.str();
  }
  return "";
}

std::string water_amount_problem(double kw, double pressure, const char* what) {
  if (1.0 + pressure / kw > 0.0) return "";
  std::ostringstream os;
  os << "the water would have no amount: W = V (1 + " << what << "/Kw) needs " << what << " > -Kw, "
     << "and " << what << " " << pressure << " Pa with kw " << kw << " Pa gives 1 + " << what
     << "/Kw = " << 1.0 + pressure / kw;
  return os.str();
}

PoreNetwork::PoreNetwork(const PoreNetworkSettings& settings)
    : settings_(settings),
      solver_(settings.solver, settings.tolerance, settings.refactor_iterations) {
  // What the computation itself needs (the tests of the network go beyond the ranges a user's
  // value is held to, which every place such a value enters checks: water_setting_out_of_range).
  if (!(settings.kw > 0.0) || !(settings.viscosity > 0.0) || !(settings.diameter > 0.0) ||
      !(settings.thickness > 0.0) || !std::isfinite(settings.u0))
    throw Error("pore network: kw, viscosity, diameter and thickness must be > 0");
}

void PoreNetwork::start(const Particles& particles, const std::vector<Shape>& shapes,
                        const Walls& walls) {
  if (!(settings_.spacing > 0.0))
    settings_.spacing = mean_particle_size(particles, shapes);  // core/particles.hpp
  if (!(settings_.spacing > 0.0))
    settings_.spacing = std::min(walls.width(), walls.height());  // no particles: corners only
  mesh_ = PoreMesh{};
  pressure_.clear();
  turnover_checks_ = 0;
  remesh(particles, walls);
  std::fill(pressure_.begin(), pressure_.end(), settings_.u0);
  set_storage();
  last_remesh_ = RemeshReport{};
}

// The storage volumes S = max(V, F).
void PoreNetwork::set_storage() {
  storage_.resize(volume_.size());
  for (std::size_t i = 0; i < volume_.size(); ++i) storage_[i] = std::max(volume_[i], floor_[i]);
}

void PoreNetwork::set_links() {
  FlowLinks links;
  links.pores = mesh_.pore_count();
  for (std::size_t k = 0; k < mesh_.pipes.size(); ++k) {
    links.pipe_pores.push_back({mesh_.pipes[k].pore[0], mesh_.pipes[k].pore[1]});
    links.pipe_conductance.push_back(pipe_conductance_[k]);
  }
  for (std::size_t k = 0; k < mesh_.wall_faces.size(); ++k) {
    const WallFace& face = mesh_.wall_faces[k];
    if (!drains_[face.side].open) continue;
    links.drain_pore.push_back(face.pore);
    links.drain_side.push_back(face.side);
    links.drain_conductance.push_back(face_conductance_[k]);
  }
  solver_.set_links(std::move(links));
  drains_changed_ = false;
}

namespace {

// Floors (see the header): kMinVoidFraction of the triangle, at least 1e-3 of the mean one's.
std::vector<double> storage_floors(const std::vector<double>& triangle_area, double thickness) {
  double mean_area = 0.0;
  for (double a : triangle_area) mean_area += a;
  mean_area /= static_cast<double>(std::max<std::size_t>(triangle_area.size(), 1));
  std::vector<double> floor(triangle_area.size());
  for (std::size_t i = 0; i < floor.size(); ++i)
    floor[i] = kMinVoidFraction * thickness * std::max(triangle_area[i], 1e-3 * mean_area);
  return floor;
}

// Rate-form volume minus exact volume, over t times the triangle area, for the pores that kept
// their triangle.
void measure_drift(const std::vector<int>& same_as_old, const std::vector<double>& old_volume,
                   const std::vector<double>& exact, const std::vector<double>& triangle_area,
                   double thickness, RemeshReport& report) {
  double worst = 0.0, sum2 = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < same_as_old.size(); ++k) {
    if (same_as_old[k] < 0) continue;
    const double drift = (old_volume[static_cast<std::size_t>(same_as_old[k])] - exact[k]) /
                         (thickness * triangle_area[k]);
    worst = std::max(worst, std::fabs(drift));
    sum2 += drift * drift;
    ++count;
  }
  report.max_volume_drift = worst;
  report.rms_volume_drift = count > 0 ? std::sqrt(sum2 / count) : 0.0;
}

double sum_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}

double weighted_sum(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

void PoreNetwork::remesh(const Particles& particles, const Walls& walls) {
  const double t = settings_.thickness, kw = settings_.kw;
  const bool first = mesh_.pore_count() == 0;
  // Vapour, if any, travels as the pressure its pore's water would have if it were stretched to
  // fill the void, u* = PV - Kw Phi / S (the same water, W = V + S u* / Kw): remapped and shifted
  // as any pressure, and turned back into vapour below PV at the end.
  if (settings_.cavitates() && !first)
    for (std::size_t k = 0; k < vapour_.size(); ++k)
      if (vapour_[k] > 0.0)
        pressure_[k] = settings_.vapour_pressure - kw * vapour_[k] / storage_[k];
  PoreMesh mesh = build_pore_mesh(particles, walls, settings_.spacing, first ? nullptr : &mesh_);
  std::vector<Vec2> positions;
  polydem::vertex_positions(mesh, particles, walls, positions);
  PoreGeometry geometry = compute_pore_geometry(mesh, positions, particles, walls, t);
  std::vector<double> floor = storage_floors(geometry.triangle_area, t);
  const std::size_t n = mesh.pore_count();
  std::vector<double> storage(n);
  for (std::size_t i = 0; i < n; ++i) storage[i] = std::max(geometry.void_volume[i], floor[i]);

  // Pressures (pore_remap.hpp): averaged onto the new pores, then one shift for exact water:
  // sum_k S_k shift / Kw = W_old - sum_k (V_k + S_k u_k / Kw), the two volume sums apart.
  std::vector<double> pressure(n, settings_.u0);
  if (!first) {
    if (mesh.kept_triangles) {  // the same pores: the pressures stay
      pressure = pressure_;
      RemapStats& stats = last_remesh_.remap;
      stats.same_as_old.resize(n);
      for (std::size_t k = 0; k < n; ++k) stats.same_as_old[k] = static_cast<int>(k);
      stats.unchanged = static_cast<int>(n);
      stats.changed_old = stats.changed_new = 0;
    } else {
      std::vector<Vec2> old_positions;
      polydem::vertex_positions(mesh_, particles, walls, old_positions);
      const RemapWeights weights = remap_weights(mesh_, old_positions, mesh, positions, particles,
                                                 walls, &last_remesh_.remap);
      pressure = remap_pressures(weights, storage_, pressure_);
    }
    const double volume_gap = sum_of(volume_) - sum_of(geometry.void_volume);
    const double excess_gap =
        (weighted_sum(storage_, pressure_) - weighted_sum(storage, pressure)) / kw;
    const double shift = kw * (volume_gap + excess_gap) / sum_of(storage);
    for (double& u : pressure) u += shift;
    last_remesh_.pressure_shift = shift;
    measure_drift(last_remesh_.remap.same_as_old, volume_, geometry.void_volume,
                  geometry.triangle_area, t, last_remesh_);
  }

  mesh_ = std::move(mesh);
  guard_ = turnover_guard(mesh_, positions);
  set_gradient(std::move(geometry.gradient), particles.size());
  volume_ = std::move(geometry.void_volume);
  floor_ = std::move(floor);
  pressure_ = std::move(pressure);
  set_storage();
  if (settings_.cavitates()) {
    vapour_.assign(n, 0.0);
    for (std::size_t k = 0; k < n; ++k)
      if (pressure_[k] < settings_.vapour_pressure) {
        vapour_[k] = storage_[k] * (settings_.vapour_pressure - pressure_[k]) / kw;
        pressure_[k] = settings_.vapour_pressure;
      }
  }

  const std::vector<double> lengths = pipe_lengths(mesh_, positions);
  pipe_conductance_.resize(lengths.size());
  if (settings_.pipes == PipeModel::kThroat) {
    const std::vector<double> apertures = throat_apertures(mesh_, positions, particles, walls);
    for (std::size_t k = 0; k < lengths.size(); ++k)
      pipe_conductance_[k] =
          pipe_conductance(throat_diameter(settings_.diameter, apertures[k], mesh_.spacing),
                           settings_.viscosity, lengths[k], settings_.thickness);
  } else {
    for (std::size_t k = 0; k < lengths.size(); ++k)
      pipe_conductance_[k] = pipe_conductance(settings_.diameter, settings_.viscosity, lengths[k],
                                              settings_.thickness);
  }
  const std::vector<double> faces = wall_face_lengths(mesh_, positions, walls);
  face_conductance_.resize(faces.size());
  for (std::size_t k = 0; k < faces.size(); ++k)
    face_conductance_[k] =
        pipe_conductance(settings_.diameter, settings_.viscosity, faces[k], settings_.thickness);
  wall_drift_.reset(mesh_, walls, t);
  set_links();
  steps_since_remesh_ = 0;
}

bool PoreNetwork::advance(const Particles& particles, const Walls& walls, double dt) {
  return advance(particles, walls, walls.velocity, dt);
}

bool PoreNetwork::advance(const Particles& particles, const Walls& walls,
                          const std::array<double, kWallCount>& wall_velocity, double dt) {
  if (drains_changed_) set_links();
  const std::size_t n = volume_.size();
  // V follows the geometry below the floor too; the storage stays at the floor meanwhile.
  advance_volumes(gradient_, particles, wall_velocity, dt, volume_, next_volume_);
  next_storage_.resize(n);
  wall_drift_.correct(walls, next_volume_);
  for (std::size_t i = 0; i < n; ++i) next_storage_[i] = std::max(next_volume_[i], floor_[i]);
  std::array<double, kWallCount> drain_pressure{};
  for (int s = 0; s < kWallCount; ++s) drain_pressure[s] = drains_[s].pressure;
  Cavitation cavitation{settings_.vapour_pressure, &vapour_, &next_vapour_};
  last_solve_ =
      solver_.step(volume_, next_volume_, storage_, next_storage_, pressure_, settings_.kw, dt,
                   drain_pressure, drain_flow_, settings_.cavitates() ? &cavitation : nullptr);
  if (settings_.cavitates()) vapour_.swap(next_vapour_);
  for (int s = 0; s < kWallCount; ++s) drained_volume_[s] += dt * drain_flow_[s];
  volume_.swap(next_volume_);
  storage_.swap(next_storage_);  // max(V, F) of the new volumes, as set_storage would make it
  ++steps_since_remesh_;
  // A pore turned over makes the next step remesh; the exact test runs only when the guard
  // cannot exclude it, and a mesh that passes it gets a new guard at the current positions.
  if (!may_have_turned_over(guard_, mesh_, particles, walls)) return false;
  ++turnover_checks_;
  const std::vector<Vec2> x = vertex_positions(particles, walls);
  if (has_inverted_pore(mesh_, x)) return true;
  guard_ = turnover_guard(mesh_, x);
  return false;
}

void PoreNetwork::add_particle_forces(Vec2* force, double* torque) const {
  add_pressure_forces(gradient_, pressure_, force, torque);
}

std::array<double, kWallCount> PoreNetwork::wall_forces() const {
  return wall_pressure_forces(gradient_, pressure_);
}

void PoreNetwork::set_drain(int side, const Drain& drain) {
  if (side < 0 || side >= kWallCount)
    throw Error("pore network: no wall side " + std::to_string(side));
  if (drains_[side].open != drain.open) drains_changed_ = true;
  drains_[side] = drain;
}

void PoreNetwork::permute_particles(const std::vector<int>& order) {
  relabel_particles(mesh_, order);
  relabel_particles(guard_, order);
  relabel_particles(gradient_, order);
}

std::vector<Vec2> PoreNetwork::vertex_positions(const Particles& particles,
                                                const Walls& walls) const {
  std::vector<Vec2> x;
  polydem::vertex_positions(mesh_, particles, walls, x);
  return x;
}

void PoreNetwork::set_pressure(const std::vector<double>& u) {
  if (u.size() != pressure_.size()) throw Error("pore network: one pressure per pore expected");
  pressure_ = u;
  set_storage();
}

// Per pore: 1 / (S/Kw + dt sum_j C_ij + dt C_drain), the pore's compliance over one implicit step.
std::vector<double> PoreNetwork::step_compliance(double dt) const {
  const std::size_t n = pore_count();
  std::vector<double> compliance(n);
  for (std::size_t i = 0; i < n; ++i) compliance[i] = storage_[i] / settings_.kw;
  const FlowLinks& links = solver_.links();
  for (std::size_t k = 0; k < links.pipe_pores.size(); ++k) {
    compliance[links.pipe_pores[k][0]] += dt * links.pipe_conductance[k];
    compliance[links.pipe_pores[k][1]] += dt * links.pipe_conductance[k];
  }
  for (std::size_t k = 0; k < links.drain_pore.size(); ++k)
    compliance[links.drain_pore[k]] += dt * links.drain_conductance[k];
  return compliance;
}

void PoreNetwork::added_stiffness(double dt, std::vector<double>& translation,
                                  std::vector<double>& rotation) const {
  const std::vector<double> compliance = step_compliance(dt);
  translation.assign(particle_count_, 0.0);
  rotation.assign(particle_count_, 0.0);
  const VolumeGradient& g = gradient_;
  for (std::size_t i = 0; i < g.pore_count(); ++i)
    for (int k = g.row_begin[i]; k < g.row_begin[i + 1]; ++k) {
      const std::size_t p = static_cast<std::size_t>(g.particle[k]);
      translation[p] += norm2(g.d_position[k]) / compliance[i];
      rotation[p] += g.d_angle[k] * g.d_angle[k] / compliance[i];
    }
}

void PoreNetwork::set_gradient(VolumeGradient gradient, std::size_t particle_count) {
  gradient_ = std::move(gradient);
  particle_count_ = particle_count;
  wall_gradient_sum_.fill(0.0);
  for (std::size_t i = 0; i < gradient_.pore_count(); ++i)
    for (int e = gradient_.wall_begin[i]; e < gradient_.wall_begin[i + 1]; ++e)
      wall_gradient_sum_[gradient_.wall_side[e]] += gradient_.d_wall[e];
}

std::array<double, kWallCount> PoreNetwork::sealed_wall_stiffness() const {
  return sealed_stiffness_of(storage_volume());
}

std::array<double, kWallCount> PoreNetwork::sealed_stiffness_of(double storage) const {
  const std::array<double, kWallCount>& sum = wall_gradient_sum_;
  const double compliance = storage / settings_.kw;
  std::array<double, kWallCount> k{};
  for (int s = 0; s < kWallCount; ++s) k[s] = compliance > 0.0 ? sum[s] * sum[s] / compliance : 0.0;
  return k;
}

PoreNetwork::Loads PoreNetwork::add_loads(Vec2* force, double* torque) const {
  const PressureLoads sums = add_pressure_loads(gradient_, pressure_, storage_, force, torque);
  Loads loads;
  loads.wall = sums.wall;
  loads.mean_pressure = mean_pressure_of(sums.storage_pressure, sums.storage);
  loads.sealed_stiffness = sealed_stiffness_of(sums.storage);
  return loads;
}

double PoreNetwork::water() const {
  return sum_of(volume_) + weighted_sum(storage_, pressure_) / settings_.kw - vapour_volume();
}

double PoreNetwork::vapour_volume() const { return sum_of(vapour_); }

std::size_t PoreNetwork::cavitated_pores() const {
  return static_cast<std::size_t>(
      std::count_if(vapour_.begin(), vapour_.end(), [](double phi) { return phi > 0.0; }));
}

double PoreNetwork::void_volume() const { return sum_of(volume_); }

double PoreNetwork::storage_volume() const { return sum_of(storage_); }

double PoreNetwork::mean_pressure() const {
  double weighted = 0.0, total = 0.0;
  for (std::size_t i = 0; i < storage_.size(); ++i) {
    weighted += storage_[i] * pressure_[i];
    total += storage_[i];
  }
  return mean_pressure_of(weighted, total);
}

double PoreNetwork::mean_pressure_of(double storage_pressure, double storage) const {
  return storage > 0.0 ? storage_pressure / storage : settings_.u0;
}

double PoreNetwork::min_pressure() const {
  double u = INFINITY;
  for (double x : pressure_) u = std::min(u, x);
  return pressure_.empty() ? settings_.u0 : u;
}

double PoreNetwork::max_pressure() const {
  double u = -INFINITY;
  for (double x : pressure_) u = std::max(u, x);
  return pressure_.empty() ? settings_.u0 : u;
}

}  // namespace polydem

#include "sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <sstream>
#include <string>

#include "fluid/pore_stiffness.hpp"
#include "sim/motion_guard.hpp"
#include "sim/value_checks.hpp"
#include "util/error.hpp"
#include "util/log.hpp"
#include "util/parallel.hpp"

namespace polydem {

namespace {

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(seconds, 0.0));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}
}  // namespace

Simulation::Simulation(Log& log) : log_(&log) {}
Simulation::~Simulation() = default;

void Simulation::clear() {
  Log* log = log_;
  thickness = 1.0;
  gravity = Vec2{};
  contact = ContactSettings{};
  shapes.clear();
  materials.clear();
  particles.clear();
  walls = Walls{};
  lab = Laboratory{};
  contacts.clear();
  grid = NeighborGrid{};
  pores.reset();
  rng = Random{};
  step = 0;
  time = 0.0;
  dt_fixed_ = 0.0;
  dt_safety_ = 0.1;
  dt_auto_ = true;
  dt_ = 0.0;
  max_depth_ratio_ = 0.0;
  sort_every = kDefaultSortEvery;
  sort_bin = 0.0;
  split_ = WorkSplit{};
  part_results_.clear();
  moved_beyond_skin_ = true;
  too_fast_ = -1;
  writers_.clear();
  log_ = log;
}

int Simulation::find_shape(const std::string& name) const {
  for (std::size_t k = 0; k < shapes.size(); ++k)
    if (shapes[k].name == name) return static_cast<int>(k);
  return -1;
}

int Simulation::find_material(const std::string& name) const {
  for (std::size_t k = 0; k < materials.size(); ++k)
    if (materials[k].name == name) return static_cast<int>(k);
  return -1;
}

void Simulation::add_shape(Shape shape) {
  const int k = find_shape(shape.name);
  if (k < 0) {
    shapes.push_back(std::move(shape));
    return;
  }
  if (std::find(particles.shape.begin(), particles.shape.end(), k) != particles.shape.end())
    throw Error("shape '" + shape.name + "' is already used by particles and cannot be redefined");
  shapes[k] = std::move(shape);
}

void Simulation::add_material(Material material) {
  throw_if(check_material(material));
  const int k = find_material(material.name);
  if (k < 0)
    materials.push_back(std::move(material));
  else
    materials[k] = std::move(material);
}

std::size_t Simulation::add_particle(int shape, int material, Vec2 position, double angle) {
  if (shape < 0 || shape >= static_cast<int>(shapes.size())) throw Error("no such shape");
  if (material < 0 || material >= static_cast<int>(materials.size()))
    throw Error("no such material");
  const long id = static_cast<long>(particles.size()) + 1;
  throw_if(check_particle_placement(walls, position, angle, id));
  const double rho_t = materials[material].density * thickness;
  throw_if(
      check_particle_inertia(rho_t * shapes[shape].area, rho_t * shapes[shape].polar_moment, id));
  grid.invalidate();
  return particles.add(shapes[shape], shape, material, materials[material].density, thickness,
                       position, angle);
}

// ---------------------------------------------------------------- time step

double Simulation::critical_timestep() const {
  double dt = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Material& m = materials[particles.material[i]];
    const Shape& s = shapes[particles.shape[i]];
    double k = std::max(effective_normal_stiffness(contact, m.kn, 2.0 * s.radius), m.ks);
    if (walls.active && walls.kn > 0.0)
      k = std::max(k, effective_normal_stiffness(contact, walls.kn, 2.0 * s.radius));
    if (k <= 0.0) continue;
    const double r = s.radius;
    const double translation = std::sqrt(particles.mass[i] / k);
    const double rotation = std::sqrt(particles.inertia[i] / (k * r * r));
    const double local = 2.0 * std::min(translation, rotation);
    if (dt == 0.0 || local < dt) dt = local;
  }
  return dt;
}

// The water's stiffness through one implicit step of length dt falls as dt grows (more water
// flows away within the step), so the limit is a fixed point: start from the contacts' step and
// shorten it until it is within the water's limit for itself.
double Simulation::water_step_bound(double dt) const {
  double limit = std::numeric_limits<double>::infinity();
  if (!pores || particles.empty() || !(dt > 0.0)) return limit;
  // Each grain moving alone (its own water stiffness, the per-pore estimate).
  std::vector<double> translation, rotation;
  pores->network().added_stiffness(dt, translation, rotation);
  for (std::size_t i = 0; i < particles.size() && i < translation.size(); ++i) {
    const Material& m = materials[particles.material[i]];
    const Shape& s = shapes[particles.shape[i]];
    const double k = std::max(effective_normal_stiffness(contact, m.kn, 2.0 * s.radius), m.ks);
    const double r = s.radius;
    if (translation[i] > 0.0)
      limit = std::min(limit, 2.0 * std::sqrt(particles.mass[i] / (k + translation[i])));
    if (rotation[i] > 0.0)
      limit = std::min(limit, 2.0 * std::sqrt(particles.inertia[i] / (k * r * r + rotation[i])));
  }
  // All the grains together: the contacts' largest squared frequency, (2 / critical step)^2, and
  // the water's, collective motions included, add up to at most the coupled system's (Weyl).
  const double critical = critical_timestep();
  const double contacts = critical > 0.0 ? 4.0 / (critical * critical) : 0.0;
  const double water =
      largest_water_frequency_squared(pores->network(), dt, particles.mass, particles.inertia);
  const double coupled = contacts + water > 0.0 ? 2.0 / std::sqrt(contacts + water)
                                                : std::numeric_limits<double>::infinity();
  return std::min(kWaterStepFraction * limit, kCoupledStepFraction * coupled);
}

double Simulation::water_limited_timestep(double dt, double* bound_at_dt) const {
  if (bound_at_dt) *bound_at_dt = std::numeric_limits<double>::infinity();
  if (!pores || particles.empty() || !(dt > 0.0)) return dt;
  for (int iteration = 0; iteration < 8; ++iteration) {
    const double allowed = water_step_bound(dt);
    if (iteration == 0 && bound_at_dt) *bound_at_dt = allowed;
    if (allowed >= dt * (1.0 - 1e-3)) return dt;
    dt = allowed;
  }
  return dt;
}

std::string Simulation::set_timestep(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw Error("time step must be positive");
  dt_fixed_ = dt;
  dt_auto_ = false;
  const double crit = critical_timestep();
  if (!(crit > 0.0 && dt > 0.2 * crit)) return "";
  std::ostringstream os;
  os << "time step " << dt << " s is more than 0.2 of the critical step " << crit
     << " s: the run may be unstable";
  return os.str();
}

void Simulation::set_timestep_auto(double safety) {
  if (!(safety > 0.0) || safety > 1.0) throw Error("auto time step safety must be in (0, 1]");
  dt_auto_ = true;
  dt_safety_ = safety;
}

double Simulation::timestep() const {
  if (!dt_auto_) return dt_fixed_;
  const double dt = dt_safety_ * critical_timestep();
  return pores ? std::min(dt, pores->step_limit()) : dt;
}

// ---------------------------------------------------------------- components

void Simulation::add_writer(std::unique_ptr<Writer> writer) {
  for (auto& w : writers_) {
    if (w->id() == writer->id()) {
      w = std::move(writer);
      return;
    }
  }
  writers_.push_back(std::move(writer));
}

bool Simulation::remove_writer(const std::string& id) {
  const auto it =
      std::find_if(writers_.begin(), writers_.end(), [&](const auto& w) { return w->id() == id; });
  if (it == writers_.end()) return false;
  writers_.erase(it);
  return true;
}

Writer* Simulation::find_writer(const std::string& id) const {
  for (const auto& w : writers_)
    if (w->id() == id) return w.get();
  return nullptr;
}

// ---------------------------------------------------------------- the step

void Simulation::update_outlines() {
  const long n = static_cast<long>(particles.size());
#pragma omp parallel for schedule(static) if (n > kParallelThreshold)
  for (long i = 0; i < n; ++i) particles.update_outline(i, shapes[particles.shape[i]]);
}

// Central differences (leapfrog), as in PFC: forces at x(t) with the velocities v(t - dt/2),
// then v(t + dt/2) = v(t - dt/2) + dt (F + F_damp) / m and x(t + dt) = x(t) + dt v(t + dt/2).
// The state between steps is (x, v, tangential history): nothing needs recomputing at the
// start of a run or after a restart, so continuation is bit-identical.
//
// One parallel region per step, one part per thread (WorkSplit): the part's pairs (the first
// thread starts with the pore network's pending step, sim/pore_pressure.hpp); a barrier;
// then the part's particles (particle_pass: net force and, when stepping, kick, drift and
// outline at once; the sum of a particle reads only pair slots and its own position, so moving
// it does not disturb another particle's sum). Every part writes its own slots and every sum
// runs in a fixed order (add_pair_forces), so the result does not depend on the number of
// threads.
void Simulation::compute_forces(double dt, ForceMode mode) {
  const bool step = mode == ForceMode::Step;
  // Stepping, the previous step has checked the list part by part (moved_beyond_skin_).
  const bool rebuild =
      step ? (moved_beyond_skin_ || !grid.valid_for(particles)) : grid.needs_rebuild(particles);
  moved_beyond_skin_ = false;
  if (rebuild) {
    grid.build(particles, fresh_pairs_);
    contacts.replace_pairs(fresh_pairs_);
    contacts.index_by_particle(particles.size());
  }
  if (contacts.particle_begin.size() != particles.size() + 1)
    contacts.index_by_particle(particles.size());
  // One part per thread when there is enough work to share.
  const long np = static_cast<long>(particles.size());
  const bool share =
      np > kParallelThreshold || static_cast<long>(contacts.size()) > kParallelThreshold;
  split_.update(contacts, particles.size(), share ? max_threads() : 1, rebuild);
  const int parts = split_.parts();
  part_results_.resize(static_cast<std::size_t>(parts));
  if (walls.active) walls.tangential.resize(kWallCount * particles.size(), 0.0);
  timer_.lap(Section::Neigh);

  // The pore pressure's forces G^T u: of the pending step (the last drift), which the first
  // thread completes at the start of the pair phase while the others evaluate pairs, or of the
  // current pressures. Their arrays keep their addresses (PorePressure::forces).
  if (pores && pores->particle_count() != particles.size())
    throw Error("the pore network was made for " + std::to_string(pores->particle_count()) +
                " particles, not " + std::to_string(particles.size()) +
                ": particles added or deleted after a cylinder shear need a new one (consolidate "
                "or shear again)");
  const bool pore_step = pores && pores->pending();
  double pore_seconds = 0.0;
  bool pore_remeshed = false;
  std::exception_ptr pore_error;
  const ExternalForces water = pores ? pores->forces() : ExternalForces{};
  const ParticleTerms terms{shapes,  materials, contact, walls, walls.imposed_field(),
                            gravity, water};
  Particles& p = particles;
  using clock = SectionTimer::clock;
#pragma omp parallel num_threads(parts) if (parts > 1)
  {
    if (pore_step && thread_index() == 0) {
      // Errors (a mesh that cannot be made) leave the parallel region as exceptions after it.
      const clock::time_point start = clock::now();
      try {
        pore_remeshed = pores->complete(p, walls);
      } catch (...) {
        pore_error = std::current_exception();
      }
      pore_seconds = std::chrono::duration<double>(clock::now() - start).count();
    }
    // One part per thread; should the runtime give fewer threads, they share the parts. Each
    // part is timed, for the next split.
    for (int t = thread_index(); t < parts; t += team_size()) {
      const clock::time_point start = clock::now();
      PairForceStats& deepest = part_results_[t].pairs;
      deepest = PairForceStats{};
      evaluate_pairs(p, pair_table_, contact, terms.field, dt, step, contacts, split_.first_pair(t),
                     split_.last_pair(t), deepest);
      split_.add_seconds(WorkSplit::kPairs, t,
                         std::chrono::duration<double>(clock::now() - start).count());
    }
#pragma omp barrier
#pragma omp master
    timer_.lap(Section::Pair, Section::Pore, pore_seconds);
    for (int t = thread_index(); t < parts; t += team_size()) {
      const clock::time_point start = clock::now();
      PartResult& result = part_results_[t];
      const long first = split_.first_particle(t);
      const long last = split_.last_particle(t);
      particle_pass(p, contacts, terms, walls.tangential.data(), dt, mode, first, last,
                    result.particles);
      // The neighbour-list check, on the particles this thread has just moved (no serial loop
      // reads every particle: that would pull the other threads' data into this cache).
      result.moved_beyond_skin = step && grid.moved_beyond_skin(p, first, last);
      split_.add_seconds(WorkSplit::kParticles, t,
                         std::chrono::duration<double>(clock::now() - start).count());
    }
  }
  if (pore_error) std::rethrow_exception(pore_error);
  // The first part's pairs start after the pore step: the next split gives it fewer (a remesh,
  // some hundred times an ordinary step, once in a few hundred steps, is left out).
  if (pore_step && !pore_remeshed) split_.add_seconds(WorkSplit::kPairs, 0, pore_seconds);
  if (step) walls.move(dt);
  walls.water = pores ? pores->wall_forces() : std::array<double, kWallCount>{};
  if (pores && step) pores->defer(walls, dt);
  timer_.lap(Section::Update);

  // Serial: the few wall contacts in particle order (parts are consecutive ranges), the flags
  // of the parts, and the deepest overlaps, the first on a tie.
  walls.touching.clear();
  moved_beyond_skin_ = false;
  too_fast_ = -1;
  PairForceStats pair_worst;
  WallForceStats wall_worst;
  for (const PartResult& r : part_results_) {
    const ParticlePassResult& pr = r.particles;
    walls.touching.insert(walls.touching.end(), pr.wall_contacts.begin(), pr.wall_contacts.end());
    moved_beyond_skin_ = moved_beyond_skin_ || r.moved_beyond_skin;
    if (pr.too_fast >= 0 && (too_fast_ < 0 || particles.id[pr.too_fast] < particles.id[too_fast_]))
      too_fast_ = pr.too_fast;
    if (r.pairs.max_depth_ratio > pair_worst.max_depth_ratio) pair_worst = r.pairs;
    if (pr.walls.max_depth_ratio > wall_worst.max_depth_ratio) wall_worst = pr.walls;
  }
  collect_wall_forces(walls);
  check_depth(pair_worst, wall_worst);
  timer_.lap(Section::Other);
}

void Simulation::check_depth(const PairForceStats& pair_worst, const WallForceStats& wall_worst) {
  max_depth_ratio_ = std::max(pair_worst.max_depth_ratio, wall_worst.max_depth_ratio);
  if (max_depth_ratio_ <= max_depth_ratio_allowed) return;
  std::ostringstream os;
  os << "step " << step << ": overlap too deep (depth " << max_depth_ratio_
     << " of the particle radius) between ";
  if (pair_worst.max_depth_ratio >= wall_worst.max_depth_ratio) {
    const PairIndex pr = contacts.pairs[pair_worst.worst_pair];
    os << "particles " << particles.id[pr.i] << " and " << particles.id[pr.j];
  } else {
    os << "particle " << particles.id[wall_worst.worst_particle] << " and the "
       << wall_name(wall_worst.worst_wall) << " wall";
  }
  os << ": the time step is too large, the stiffness too low for the load, or a wall moves "
        "too fast";
  throw Error(os.str());
}

void Simulation::check_motion() const {
  // A particle moving more than half its radius in one step means the run has blown up.
  if (too_fast_ >= 0) throw Error(too_fast_message(*this, static_cast<std::size_t>(too_fast_)));
}

void Simulation::step_once() {
  if (sort_every > 0 && step % sort_every == 0) sort_particles();
  compute_forces(dt_, ForceMode::Step);
  ++step;
  time += dt_;
}

void Simulation::complete_pore_step() {
  if (!pores || !pores->pending()) return;
  pores->complete(particles, walls);
  walls.water = pores->wall_forces();
}

void Simulation::prepare_run() {
  complete_pore_step();  // the time step reads the network's stiffness
  if (materials.empty() && !particles.empty()) throw Error("no material defined");
  pair_table_.build(materials);
  dt_ = timestep();
  if (!particles.empty() && !(dt_ > 0.0))
    throw Error("the time step is zero: set `timestep` or give the materials a stiffness");
  if (grid.skin() <= 0.0) {
    // Skin: a tenth of the smallest bounding radius, so that lists last tens of steps.
    double rmin = 0.0;
    for (double r : particles.radius) rmin = (rmin == 0.0 || r < rmin) ? r : rmin;
    grid.set_skin(0.2 * rmin);
  }
  update_outlines();
}

void Simulation::setup_forces() {
  prepare_run();
  compute_forces(dt_, ForceMode::Measure);
}

RunSummary Simulation::run(long steps, Stage* stage) {
  if (steps < 0) throw Error("number of steps must be non-negative");
  if (step < 0 || steps > std::numeric_limits<long>::max() - step)
    throw Error("the step counter (" + std::to_string(step) + ") cannot advance by " +
                std::to_string(steps) + " steps: it would pass " +
                std::to_string(std::numeric_limits<long>::max()));
  stage_ = stage;  // for the writers, until the run ends (also by an error)
  struct StageScope {
    const Stage*& slot;
    ~StageScope() { slot = nullptr; }
  } stage_scope{stage_};
  setup_forces();
  if (stage) stage->setup(*this);
  for (auto& w : writers_) w->start_of_run(*this);

  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  auto last_progress = start;
  const long first_step = step;
  long done = 0;
  timer_.start();
  while (done < steps && !(stage && stage->finished(*this))) {
    step_once();
    ++done;
    if (stage) stage->end_of_step(*this);
    timer_.lap(Section::Stage);
    // Checked on every step: cheap next to the contacts, and a blown-up run must stop at once.
    check_motion();
    check_walls_apart(walls, step);
    const bool last = done == steps || (stage && stage->finished(*this));
    timer_.lap(Section::Other);
    if (pores && pores->pending() &&
        std::any_of(writers_.begin(), writers_.end(),
                    [&](const auto& w) { return w->due(*this, last); })) {
      complete_pore_step();
      timer_.lap(Section::Pore);
    }
    for (auto& w : writers_) w->after_step(*this, last);
    timer_.lap(Section::Output);
    if ((done & 255) == 0) {
      const auto now = clock::now();
      const double since = std::chrono::duration<double>(now - last_progress).count();
      if (since >= progress_interval) {
        last_progress = now;
        const double elapsed = std::chrono::duration<double>(now - start).count();
        double fraction = static_cast<double>(done) / static_cast<double>(steps);
        if (stage && stage->progress(*this) >= 0.0) fraction = stage->progress(*this);
        std::ostringstream os;
        os << (stage ? stage->name() : std::string("run")) << ": step " << step << ", "
           << static_cast<int>(100.0 * fraction) << "% done";
        if (fraction > 0.0)
          os << ", about " << format_duration(elapsed * (1.0 - fraction) / fraction) << " left";
        log_->progress(os.str());
      }
    }
    timer_.lap(Section::Other);
  }
  complete_pore_step();  // the state a run leaves is complete (output, restarts, commands)
  timer_.lap(Section::Pore);
  if (done == 0) {
    for (auto& w : writers_) w->after_step(*this, true);
  } else {
    check_final_overlaps(*this);  // the blow-up check on the state the last step left
  }
  for (auto& w : writers_) w->end_of_run(*this);
  timer_.lap(Section::Output);
  RunSummary summary;
  summary.steps = step - first_step;
  summary.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
  summary.threads = max_threads();
  std::ostringstream os;
  os << "Loop time of " << summary.wall_seconds << " on " << summary.threads << " threads for "
     << summary.steps << " steps with " << particles.size() << " particles";
  log_->line(os.str());
  const double rate = summary.wall_seconds > 0.0 ? static_cast<double>(summary.steps) *
                                                       particles.size() / summary.wall_seconds
                                                 : 0.0;
  std::ostringstream perf;
  perf.precision(4);
  perf << "Performance: " << rate << " particle-steps/s";
  log_->line(perf.str());
  summary.section_seconds = timer_.seconds();
  if (summary.steps > 0) log_section_table(summary);
  return summary;
}

}  // namespace polydem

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

#include "sim/gravity.hpp"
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
  contact = ContactSettings{};
  shapes.clear();
  materials.clear();
  particles.clear();
  walls = Walls{};
  lab = Laboratory{};
  contacts.clear();
  grid = NeighborGrid{};
  forces_.clear();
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
  double dt = dt_safety_ * critical_timestep();
  for (const auto& term : forces_) dt = std::min(dt, term->timestep_bound());
  return dt;
}

// ---------------------------------------------------------------- components

void Simulation::add_force(std::unique_ptr<ForceTerm> term) {
  for (auto& t : forces_) {
    if (t->kind() == term->kind()) {
      t = std::move(term);
      return;
    }
  }
  forces_.push_back(std::move(term));
}

bool Simulation::remove_force(const std::string& kind) {
  const auto it = std::find_if(forces_.begin(), forces_.end(),
                               [&](const auto& t) { return t->kind() == kind; });
  if (it == forces_.end()) return false;
  forces_.erase(it);
  return true;
}

ForceTerm* Simulation::find_force(const std::string& kind) const {
  for (const auto& t : forces_)
    if (t->kind() == kind) return t.get();
  return nullptr;
}

void Simulation::set_gravity(Vec2 acceleration) {
  throw_if(check_gravity(acceleration));
  if (acceleration.x == 0.0 && acceleration.y == 0.0)
    remove_force(Gravity::kKind);
  else
    add_force(std::make_unique<Gravity>(acceleration));
}

Vec2 Simulation::gravity() const {
  const Gravity* g = find_force<Gravity>();
  return g ? g->acceleration() : Vec2{};
}

void Simulation::complete_force_terms() {
  bool any = false;
  for (const auto& term : forces_) {
    any = any || term->pending();
    term->complete(*this);
  }
  if (any) set_wall_term_forces();
}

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

  // The force terms: their checks, and the work the last step deferred to this one (the pore
  // network's pressure solve), which the first thread does at the start of the pair phase while
  // the others evaluate pairs; their forces are summed per part after it.
  for (const auto& term : forces_) term->prepare_step(*this);
  const bool term_work = std::any_of(forces_.begin(), forces_.end(),
                                     [](const auto& term) { return term->pending(); });
  double term_seconds = 0.0;
  bool term_unusual = false;
  std::exception_ptr term_error;
  for (int order = 0; order < 2; ++order) {
    const bool used = std::any_of(forces_.begin(), forces_.end(), [&](const auto& term) {
      return static_cast<int>(term->order()) == order;
    });
    term_force_[order].resize(used ? particles.size() : 0);
    term_torque_[order].resize(used ? particles.size() : 0);
  }
  ParticleTerms terms{shapes, materials, contact, walls, walls.imposed_field(), {}, {}};
  terms.before = term_forces(ForceTerm::Order::BeforeContacts);
  terms.after = term_forces(ForceTerm::Order::AfterContacts);
  Particles& p = particles;
  using clock = SectionTimer::clock;
#pragma omp parallel num_threads(parts) if (parts > 1)
  {
    if (term_work && thread_index() == 0) {
      // Errors (a mesh that cannot be made) leave the parallel region as exceptions after it.
      const clock::time_point start = clock::now();
      try {
        for (const auto& term : forces_)
          if (term->pending()) term_unusual = term->pair_phase(*this) || term_unusual;
      } catch (...) {
        term_error = std::current_exception();
      }
      term_seconds = std::chrono::duration<double>(clock::now() - start).count();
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
    timer_.lap(Section::Pair, Section::Pore, term_seconds);
    for (int t = thread_index(); t < parts; t += team_size()) {
      const clock::time_point start = clock::now();
      PartResult& result = part_results_[t];
      const long first = split_.first_particle(t);
      const long last = split_.last_particle(t);
      if (!term_error) sum_term_forces(first, last);
      particle_pass(p, contacts, terms, walls.tangential.data(), dt, mode, first, last,
                    result.particles);
      // The neighbour-list check, on the particles this thread has just moved (no serial loop
      // reads every particle: that would pull the other threads' data into this cache).
      result.moved_beyond_skin = step && grid.moved_beyond_skin(p, first, last);
      split_.add_seconds(WorkSplit::kParticles, t,
                         std::chrono::duration<double>(clock::now() - start).count());
    }
  }
  if (term_error) std::rethrow_exception(term_error);
  // The first part's pairs start after the terms' work: the next split gives it fewer (a
  // remesh, some hundred times an ordinary step, once in a few hundred steps, is left out).
  if (term_work && !term_unusual) split_.add_seconds(WorkSplit::kPairs, 0, term_seconds);
  if (step) walls.move(dt);
  set_wall_term_forces();
  if (step)
    for (const auto& term : forces_) term->after_drift(*this, dt);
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

void Simulation::sum_term_forces(long first, long last) {
  for (int order = 0; order < 2; ++order) {
    if (term_force_[order].empty()) continue;
    Vec2* force = term_force_[order].data();
    double* torque = term_torque_[order].data();
    std::fill(force + first, force + last, Vec2{});
    std::fill(torque + first, torque + last, 0.0);
    for (const auto& term : forces_)
      if (static_cast<int>(term->order()) == order)
        term->add_particle_forces(*this, first, last, force, torque);
  }
}

ExternalForces Simulation::term_forces(ForceTerm::Order order) const {
  const int k = static_cast<int>(order);
  if (term_force_[k].empty()) return {};
  return {term_force_[k].data(), term_torque_[k].data()};
}

Vec2 Simulation::term_force_on(std::size_t i) const {
  Vec2 f;
  const auto& before = term_force_[static_cast<int>(ForceTerm::Order::BeforeContacts)];
  const auto& after = term_force_[static_cast<int>(ForceTerm::Order::AfterContacts)];
  if (i < before.size()) f = before[i];
  if (i < after.size()) f += after[i];
  return f;
}

void Simulation::set_wall_term_forces() {
  std::array<double, kWallCount> sum{};
  for (const auto& term : forces_) {
    const std::array<double, kWallCount> f = term->boundary_forces();
    for (int s = 0; s < kWallCount; ++s) sum[s] += f[s];
  }
  walls.water = sum;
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

void Simulation::prepare_run() {
  complete_force_terms();  // the time step reads the terms' bounds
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
    if (std::any_of(forces_.begin(), forces_.end(), [](const auto& t) { return t->pending(); }) &&
        std::any_of(writers_.begin(), writers_.end(),
                    [&](const auto& w) { return w->due(*this, last); })) {
      complete_force_terms();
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
  complete_force_terms();  // the state a run leaves is complete (output, restarts, commands)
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

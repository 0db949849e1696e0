// The step loop of the Simulation (sim/simulation.hpp): a force evaluation, one time step, a
// run. The model, state and components are in simulation_state.cpp, the force terms' part of
// the step in force_terms.cpp, the time step in timestep.cpp, the storage sort in
// storage_sort.cpp, what the log says of a run in run_report.cpp.
#include "sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <limits>
#include <sstream>
#include <string>

#include "sim/motion_guard.hpp"
#include "util/error.hpp"
#include "util/log.hpp"
#include "util/parallel.hpp"

namespace polydem {

// ---------------------------------------------------------------- the step

void Simulation::update_outlines() {
  const long n = static_cast<long>(particles_.size());
#pragma omp parallel for schedule(static) if (n > kParallelThreshold)
  for (long i = 0; i < n; ++i) particles_.update_outline(i, shapes_[particles_.shape[i]]);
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
      step ? (moved_beyond_skin_ || !grid_.valid_for(particles_)) : grid_.needs_rebuild(particles_);
  moved_beyond_skin_ = false;
  if (rebuild) {
    grid_.build(particles_, fresh_pairs_);
    contacts_.replace_pairs(fresh_pairs_);
    contacts_.index_by_particle(particles_.size());
  }
  if (contacts_.particle_begin.size() != particles_.size() + 1)
    contacts_.index_by_particle(particles_.size());
  // One part per thread when there is enough work to share.
  const long np = static_cast<long>(particles_.size());
  const bool share =
      np > kParallelThreshold || static_cast<long>(contacts_.size()) > kParallelThreshold;
  split_.update(contacts_, particles_.size(), share ? max_threads() : 1, rebuild);
  const int parts = split_.parts();
  part_results_.resize(static_cast<std::size_t>(parts));
  Boundary& box = *boundary_;
  if (box.present()) box.tangential.resize(kWallCount * particles_.size(), 0.0);
  timer_.lap(Section::Neigh);

  // The force terms: their checks, and the work the last step deferred to this one (the pore
  // network's pressure solve), which the first thread does at the start of the pair phase while
  // the others evaluate pairs; their forces are summed per part after it.
  for (const auto& term : forces_) term->prepare_step(*this);
  const bool term_work =
      std::any_of(forces_.begin(), forces_.end(), [](const auto& term) { return term->pending(); });
  double term_seconds = 0.0;
  bool term_unusual = false;
  std::exception_ptr term_error;
  for (int order = 0; order < 2; ++order) {
    const bool used = std::any_of(forces_.begin(), forces_.end(), [&](const auto& term) {
      return static_cast<int>(term->order()) == order;
    });
    term_force_[order].resize(used ? particles_.size() : 0);
    term_torque_[order].resize(used ? particles_.size() : 0);
  }
  ParticleTerms terms{shapes_, materials_, contact_, box, box.imposed_field(), {}, {}};
  terms.before = term_forces(ForceTerm::Order::BeforeContacts);
  terms.after = term_forces(ForceTerm::Order::AfterContacts);
  if (step) {
    step_reversed_.resize(particles_.size());
    terms.reversed = step_reversed_.data();
  }
  Particles& p = particles_;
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
      evaluate_pairs(p, pair_table_, contact_, terms.field, dt, step, contacts_,
                     split_.first_pair(t), split_.last_pair(t), deepest);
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
      // Four walls (the laboratory's box) without a virtual call per particle.
      if (walls_)
        particle_pass<Walls>(p, contacts_, terms, box.tangential.data(), dt, mode, first, last,
                             result.particles);
      else
        particle_pass<Boundary>(p, contacts_, terms, box.tangential.data(), dt, mode, first, last,
                                result.particles);
      // The neighbour-list check, on the particles this thread has just moved (no serial loop
      // reads every particle: that would pull the other threads' data into this cache).
      result.moved_beyond_skin = step && grid_.moved_beyond_skin(p, first, last);
      split_.add_seconds(WorkSplit::kParticles, t,
                         std::chrono::duration<double>(clock::now() - start).count());
    }
  }
  if (term_error) std::rethrow_exception(term_error);
  // The first part's pairs start after the terms' work: the next split gives it fewer (a
  // remesh, some hundred times an ordinary step, once in a few hundred steps, is left out).
  if (term_work && !term_unusual) split_.add_seconds(WorkSplit::kPairs, 0, term_seconds);
  if (step) box.move(dt);
  set_wall_term_forces();
  if (step)
    for (const auto& term : forces_) term->after_drift(*this, dt);
  timer_.lap(Section::Update);

  // Serial: the few wall contacts in particle order (parts are consecutive ranges), the flags
  // of the parts, and the deepest overlaps, the first on a tie.
  box.touching.clear();
  moved_beyond_skin_ = false;
  too_fast_ = -1;
  PairForceStats pair_worst;
  WallForceStats wall_worst;
  for (const PartResult& r : part_results_) {
    const ParticlePassResult& pr = r.particles;
    box.touching.insert(box.touching.end(), pr.wall_contacts.begin(), pr.wall_contacts.end());
    moved_beyond_skin_ = moved_beyond_skin_ || r.moved_beyond_skin;
    if (pr.too_fast >= 0 &&
        (too_fast_ < 0 || particles_.id[pr.too_fast] < particles_.id[too_fast_]))
      too_fast_ = pr.too_fast;
    if (r.pairs.max_depth_ratio > pair_worst.max_depth_ratio) pair_worst = r.pairs;
    if (pr.walls.max_depth_ratio > wall_worst.max_depth_ratio) wall_worst = pr.walls;
  }
  box.collect_contacts();
  if (step) {
    // In storage order, serially: the same sums for any number of threads.
    double reversed = 0.0;
    long count = 0;
    for (double e : step_reversed_) {
      reversed += e;
      count += e > 0.0;
    }
    unstable_guard_.observe(*this, count, reversed);
  }
  check_depth(pair_worst, wall_worst);
  timer_.lap(Section::Other);
}

void Simulation::check_depth(const PairForceStats& pair_worst, const WallForceStats& wall_worst) {
  max_depth_ratio_ = std::max(pair_worst.max_depth_ratio, wall_worst.max_depth_ratio);
  if (max_depth_ratio_ <= max_depth_ratio_allowed_) return;
  std::ostringstream os;
  os << "step " << step_ << ": overlap too deep (depth " << max_depth_ratio_
     << " of the particle radius) between ";
  if (pair_worst.max_depth_ratio >= wall_worst.max_depth_ratio) {
    const PairIndex pr = contacts_.pairs[pair_worst.worst_pair];
    os << "particles " << particles_.id[pr.i] << " and " << particles_.id[pr.j];
  } else {
    os << "particle " << particles_.id[wall_worst.worst_particle] << " and the "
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

void Simulation::warn_if_beyond_multi_contact_step() const {
  // A fixed step above the estimate of the contacts together (an automatic one is checked by
  // the `timestep` command's bound on S, and both by the unstable-step guard during the run).
  if (dt_auto_ || particles_.empty()) return;
  const double multi = multi_contact_timestep();
  if (!(multi > 0.0 && dt_ > multi)) return;
  std::ostringstream os;
  os << "step " << step_ << ": the fixed time step " << dt_ << " s is " << dt_ / multi
     << " times the multi-contact estimate " << multi
     << " s of the contacts as they are (thermo dtmulti): the run is likely unstable "
        "(the unstable-step guard will stop it if so); reduce the time step";
  log_->warning(os.str());
}

void Simulation::step_once() {
  if (sort_every_ > 0 && step_ % sort_every_ == 0) sort_particles();
  compute_forces(dt_, ForceMode::Step);
  ++step_;
  time_ += dt_;
}

void Simulation::prepare_run() {
  complete_force_terms();  // the time step reads the terms' bounds
  if (materials_.empty() && !particles_.empty()) throw Error("no material defined");
  pair_table_.build(materials_);
  dt_ = timestep();
  if (!particles_.empty() && !(dt_ > 0.0))
    throw Error("the time step is zero: set `timestep` or give the materials a stiffness");
  if (grid_.skin() <= 0.0) {
    // Skin: a fifth of the smallest bounding radius, so that lists last tens of steps.
    double rmin = 0.0;
    for (double r : particles_.radius) rmin = (rmin == 0.0 || r < rmin) ? r : rmin;
    grid_.set_skin(0.2 * rmin);
  }
  update_outlines();
}

void Simulation::setup_forces() {
  prepare_run();
  compute_forces(dt_, ForceMode::Measure);
}

RunSummary Simulation::run(long steps, Stage* stage) {
  if (steps < 0) throw Error("number of steps must be non-negative");
  if (step_ < 0 || steps > std::numeric_limits<long>::max() - step_)
    throw Error("the step counter (" + std::to_string(step_) + ") cannot advance by " +
                std::to_string(steps) + " steps: it would pass " +
                std::to_string(std::numeric_limits<long>::max()));
  stage_ = stage;  // for the writers, until the run ends (also by an error)
  struct StageScope {
    const Stage*& slot;
    ~StageScope() { slot = nullptr; }
  } stage_scope{stage_};
  setup_forces();
  unstable_guard_.reset();
  warn_if_beyond_multi_contact_step();
  if (stage) stage->setup(*this);
  for (auto& w : writers_) w->start_of_run(*this);

  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  auto last_progress = start;
  const long first_step = step_;
  long done = 0;
  timer_.start();
  while (done < steps && !(stage && stage->finished(*this))) {
    step_once();
    ++done;
    if (stage) stage->end_of_step(*this);
    timer_.lap(Section::Stage);
    // Checked on every step: cheap next to the contacts, and a blown-up run must stop at once.
    check_motion();
    check_boundary_apart(*boundary_, step_);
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
      if (std::chrono::duration<double>(now - last_progress).count() >= progress_interval_) {
        last_progress = now;
        report_progress(stage, done, steps, std::chrono::duration<double>(now - start).count());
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
  summary.steps = step_ - first_step;
  summary.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
  summary.threads = max_threads();
  summary.section_seconds = timer_.seconds();
  log_run_summary(summary);
  return summary;
}

}  // namespace polydem

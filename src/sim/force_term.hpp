#pragma once
// The third kind of component of a Simulation (beside the Stage and the Writers,
// sim/component.hpp): a force term is anything other than the contacts that adds forces and
// torques to the grains or to the boundary (gravity, the pore water of the cylinder method, a
// body force on a subset, a spring to a point). After LAMMPS's fix hooks and HOOMD-blue's force
// computes: the Simulation keeps one list of them, and its step loop calls the same hooks of each,
// in the order they were added, without knowing what any of them is.
//
// A step with force terms (sim/simulation.cpp):
//   serial        prepare_step(): each term may check the state (the particles it was made for)
//   pair phase    on thread 0, pair_phase(): the work the last step deferred (the pore network's
//                 pressure solve), while the other threads evaluate contacts; reads positions,
//                 velocities and the boundary, writes only the term's own state
//   particle pass add_particle_forces() for each part's particles: the term's force and torque,
//                 added to the particle's sum before the contacts (order() BeforeContacts) or after
//                 them and the boundary's contacts (AfterContacts); the order of every sum is
//                 fixed, so results do not depend on the thread count
//   serial        after_drift(): the positions are x_{n+1}; the term may defer work to the next
//                 step's pair phase (pending() is then true until complete() has run)
//   between steps complete() before anything reads the state (due output, the storage sort,
//                 the end of a run, a restart), permute() after the storage sort
// and besides: a bound on the time step, a force on each face of the boundary, and its part of the
// dynamic stress (analysis/soil.hpp takes every term's particle forces out of the net forces).
// A term with state of its own has a restart section in io (io/restart_sections.cpp lists them);
// its thermo keywords read it through Simulation::find_force.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "boundary/walls.hpp"
#include "core/particles.hpp"

namespace polydem {

class Simulation;

class ForceTerm {
public:
  // Where a term's force enters each particle's sum, f = before + contacts + boundary + after.
  enum class Order { BeforeContacts, AfterContacts };

  explicit ForceTerm(std::string kind) : kind_(std::move(kind)) {}
  virtual ~ForceTerm() = default;
  ForceTerm(const ForceTerm&) = delete;
  ForceTerm& operator=(const ForceTerm&) = delete;

  // What the term is ("gravity", "pore_water"): a Simulation holds at most one of each kind.
  const std::string& kind() const { return kind_; }
  virtual Order order() const { return Order::AfterContacts; }

  // Before the force evaluation of every step and of a run's start (serial; the state is that
  // of the drift before it, or the current one). Throws polydem::Error when the term cannot act
  // on this state (say, it was made for other particles).
  virtual void prepare_step(const Simulation&) const {}
  // Whether pair_phase has work in this step: the work after_drift deferred.
  virtual bool pending() const { return false; }
  // Runs that work (on thread 0 during the pair phase, or between steps from complete()). Returns
  // true when it was out of the ordinary (the pore network remeshed), so that the step's work
  // split leaves its time out.
  virtual bool pair_phase(const Simulation&) { return false; }
  // Its forces and torques on particles first <= i < last (storage index), added to force[i] and
  // torque[i]; complete (no work pending) or in the particle pass after the pair phase.
  virtual void add_particle_forces(const Simulation&, long /*first*/, long /*last*/,
                                   Vec2* /*force*/, double* /*torque*/) const {}
  // Its force on each wall along the wall's axis (N, +x for the left and right walls, +y for
  // the bottom and top), of the last completed step.
  virtual std::array<double, kWallCount> boundary_forces() const { return {}; }
  // After the drift of a step (positions, outlines and the boundary at x_{n+1}, dt the step).
  virtual void after_drift(const Simulation&, double /*dt*/) {}
  // The deferred work, now (nothing when none is pending).
  void complete(const Simulation& sim) {
    if (pending()) pair_phase(sim);
  }
  // The longest time step the term allows (s); infinity: no bound.
  virtual double timestep_bound() const { return std::numeric_limits<double>::infinity(); }
  // After Particles::permute(order) (the storage sort); no work is pending.
  virtual void permute(const std::vector<int>& /*order*/) {}
  // Whether the term is made for the grains and the box as they were when it started (the pore
  // network's mesh of them): a command that replaces the box, adds a grain or moves one outside
  // the step then discards it (Simulation::discard_geometry_terms), since nothing would keep it
  // true to the new geometry. Gravity is not: it acts on any grains in any box.
  virtual bool made_for_the_geometry() const { return false; }

private:
  std::string kind_;
};

}  // namespace polydem

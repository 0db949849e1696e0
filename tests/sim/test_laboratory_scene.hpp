#pragma once
// Biaxial samples for the laboratory stage tests: a small box of study polygons, consolidated
// through the ConsolidationStage, and a writer that watches every step.
#include <functional>
#include <memory>

#include "analysis/measure.hpp"
#include "analysis/soil.hpp"
#include "scene.hpp"
#include "sim/laboratory.hpp"
#include "sim/sample.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace polydem::test {

// Calls `watch` after every step of a run.
class StepWatcher : public Writer {
public:
  explicit StepWatcher(std::function<void(const Simulation&)> watch)
      : Writer("watch"), watch_(std::move(watch)) {}
  void after_step(const Simulation& sim, bool) override { watch_(sim); }

private:
  std::function<void(const Simulation&)> watch_;
};

struct LabSample {
  Log log;
  Simulation sim{log};
  LabSample() {
    log.set_screen(false);
#ifdef _OPENMP
    omp_set_num_threads(1);  // small samples: threads only cost here
#endif
  }
};

// n study polygons in a 1:2 box of about 40% solid fraction (the decks' proportions), walls
// frictionless, local damping 0.7, auto step 0.1.
inline void make_study_sample(Simulation& sim, int n, unsigned long long seed,
                              double friction = 0.5) {
  for (Shape& s : study_shapes()) sim.add_shape(s);
  sim.add_material(sand(friction));
  sim.modify_contact([&](ContactSettings& c) {
    c.damping = Damping::Local;
    c.local_alpha = 0.7;
  });
  double mean_area = 0.0;
  for (const Shape& s : sim.shapes()) mean_area += s.area / sim.shapes().size();
  const double box_area = n * mean_area / 0.40;
  const double width = std::sqrt(box_area / 2.0);
  sim.modify_walls([&](Walls& w) {
    w.active = true;
    w.friction = 0.0;
    w.position = {0.0, width, 0.0, 2.0 * width};
  });
  RandomSampleSpec spec;
  spec.count = n;
  for (int k = 0; k < 9; ++k) spec.shapes.push_back(k);
  spec.fractions.assign(9, 1.0);
  spec.material = 0;
  spec.seed = seed;
  spec.x0 = 0.0;
  spec.x1 = width;
  spec.y0 = 0.0;
  spec.y1 = 2.0 * width;
  create_random_sample(sim, spec);
  sim.set_timestep_auto(0.1);
}

// Consolidates at `pressure` (friction_override as the `friction` keyword: < 0 keeps it).
// Returns true when converged.
inline bool consolidate(Simulation& sim, double pressure, double consolidation_friction = -1.0,
                        double tolerance = 0.01, long max_steps = 400000) {
  ConsolidationOptions options;
  options.pressure = pressure;
  options.tolerance = tolerance;
  ConsolidationStage stage(options, unbalanced_force_ratio);
  const double saved = sim.contact().friction_override;
  if (consolidation_friction >= 0.0)
    sim.modify_contact([&](ContactSettings& c) { c.friction_override = consolidation_friction; });
  sim.run(max_steps, &stage);
  sim.modify_contact([&](ContactSettings& c) { c.friction_override = saved; });
  sim.boundary().stop();
  if (stage.converged()) sim.lab().consolidation_pressure = pressure;
  return stage.converged();
}

// A loose sample (manual/physics.md, Qualitative checks of the laboratory): consolidated at
// `pressure` with the interparticle friction raised to `consolidation_friction` (high friction
// keeps the grains from sliding into a dense packing), then consolidated again at the same pressure
// with the material friction, so that the contacts whose tangential force exceeds the material
// limit slip and the sample settles in equilibrium before the shear (without this second stage that
// collapse, of about 1.5% volumetric strain, happens in the first steps of the shear and is
// mistaken for the shear's contraction). Returns true when both stages converged.
inline bool consolidate_loose(Simulation& sim, double pressure,
                              double consolidation_friction = 1.0) {
  if (!consolidate(sim, pressure, consolidation_friction)) return false;
  return consolidate(sim, pressure);
}

// Copies the model and the state of `from` into `to` (a fresh Simulation): one consolidated
// sample serves several tests.
inline void copy_state(const Simulation& from, Simulation& to) {
  to.restore_model(from.thickness(), from.contact());
  to.set_gravity(from.gravity());
  to.restore_shapes(from.shapes());
  to.restore_materials(from.materials());
  to.restore_particles(from.particles());
  to.set_walls(from.walls());
  to.lab() = from.lab();
  to.set_neighbor_skin(from.neighbor_skin());
  to.restore_contacts(from.contacts());
  to.restore_clock(from.step(), from.time());
  to.set_sort(from.sort_every(), from.sort_bin());
  to.restore_timestep(from.timestep_is_auto(), from.timestep_safety(), from.timestep_fixed());
}

inline void shear(Simulation& sim, const ShearOptions& options) {
  ShearStage stage(options, particle_mean_stress);
  const double slowest =
      options.max_inertial > 0.0 ? kInertialRateFloor * options.rate : options.rate;
  const long max_steps = static_cast<long>(1.01 * options.strain / (slowest * sim.timestep())) + 10;
  sim.run(max_steps, &stage);
  sim.boundary().stop();
  sim.lab().shearing = false;
}

}  // namespace polydem::test

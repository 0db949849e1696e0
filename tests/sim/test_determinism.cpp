// Same input, same output: the state after a run does not depend on the thread count, and a
// run split in two gives the same state as one run. The sample is large enough (300 polygons)
// for every loop to be shared between threads, and the storage is sorted every 250 steps, so
// the runs reorder the particles several times, also between the parts of a split run.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "scene.hpp"
#include "sim/sample.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

std::uint64_t hash_state(const Simulation& sim) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&](double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 1099511628211ULL;
  };
  const Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    mix(static_cast<double>(p.id[i]));  // the storage order too
    mix(p.position[i].x);
    mix(p.position[i].y);
    mix(p.angle[i]);
    mix(p.velocity[i].x);
    mix(p.velocity[i].y);
    mix(p.omega[i]);
    mix(p.force[i].x);
    mix(p.force[i].y);
    mix(p.torque[i]);
  }
  for (double t : sim.contacts().tangential) mix(t);
  for (double t : sim.walls().tangential) mix(t);
  for (const Vec2& f : sim.walls().force) {
    mix(f.x);
    mix(f.y);
  }
  return h;
}

// energy: the energy law with the contact-stiffness dashpots (viscous 0.3) and the elastic cap.
void packed_box(Simulation& sim, bool energy = false) {
  for (Shape& s : study_shapes()) sim.add_shape(s);
  sim.add_material(sand());
  sim.modify_contact([&](ContactSettings& c) {
    c.damping = Damping::Local;
    c.local_alpha = 0.7;
    if (energy) {
      c.normal = NormalLaw::Energy;
      c.damping = Damping::Viscous;
      c.viscous_zeta = 0.3;
      c.dashpot = DashpotStiffness::Contact;
      c.coulomb = CoulombCap::Elastic;
    }
  });
  sim.modify_walls([&](Walls& w) {
    w.active = true;
    w.position = {0.0, 0.05, 0.0, 0.06};
  });
  sim.set_sort(250, sim.sort_bin());
  sim.set_gravity({0.0, -9.81});
  RandomSampleSpec spec;
  spec.count = 300;
  for (int s = 0; s < 9; ++s) spec.shapes.push_back(s);
  spec.fractions.assign(9, 1.0);
  spec.material = 0;
  spec.seed = 42;
  spec.x1 = 0.05;
  spec.y1 = 0.06;
  create_random_sample(sim, spec);
  sim.set_timestep_auto(0.1);
}

std::uint64_t run_with_threads(int threads, long steps, bool energy = false) {
  const ThreadCount use(threads);
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  packed_box(sim, energy);
  sim.run(steps);
  return hash_state(sim);
}

}  // namespace

TEST(Determinism, OneAndTwoThreadsGiveBitIdenticalStates) {
  EXPECT_EQ(run_with_threads(1, 3000), run_with_threads(2, 3000));
}

TEST(Determinism, OneAndTwoThreadsGiveBitIdenticalStatesUnderTheEnergyLaw) {
  EXPECT_EQ(run_with_threads(1, 3000, true), run_with_threads(2, 3000, true));
}

TEST(Determinism, SplitRunEqualsSingleRun) {
  Log log;
  log.set_screen(false);
  Simulation one(log);
  packed_box(one);
  one.run(3000);
  Simulation two(log);
  packed_box(two);
  two.run(1000);
  two.run(1234);
  two.run(766);
  EXPECT_EQ(hash_state(one), hash_state(two));
  // The storage was reordered (else the test would not test the sort).
  EXPECT_FALSE(in_creation_order(one.particles()));
}

TEST(Determinism, SameSeedSameSample) {
  Log log;
  log.set_screen(false);
  Simulation a(log);
  packed_box(a);
  Simulation b(log);
  packed_box(b);
  EXPECT_EQ(hash_state(a), hash_state(b));
  EXPECT_EQ(a.particles().size(), 300u);
}

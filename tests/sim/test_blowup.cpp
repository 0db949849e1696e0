// The blow-up guard stops a run with an error naming the step and the particles by their ids,
// also after the storage has been sorted (ids and storage indices differ), and names the same
// particles for one and two threads.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "io/io_scene.hpp"
#include "util/error.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

// 300 polygons (enough for the loops to be shared between threads), run 20 steps so that the
// storage is sorted, then `spoil` applied to the particle of that id; returns the error of the
// next run ("" when none).
template <class Spoil>
std::string error_after(int threads, int id, Spoil spoil) {
  const ThreadCount use(threads);
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  jostled_pack(sim, 20, 15);
  sim.run(20);
  EXPECT_FALSE(in_creation_order(sim.particles()));
  spoil(sim, static_cast<std::size_t>(sim.particles().index_of_id()[id - 1]));
  std::string message;
  try {
    sim.run(50);
  } catch (const Error& e) {
    message = e.what();
  }
  return message;
}

}  // namespace

TEST(BlowUp, AParticleTooFastIsNamedByItsId) {
  const auto spoil = [](Simulation& sim, std::size_t i) {
    sim.set_particle_motion(i, {500.0, 0.0}, sim.particles().omega[i]);
  };
  const std::string one = error_after(1, 137, spoil);
  EXPECT_NE(one.find("step 21: particle 137 moved too far in one step"), std::string::npos) << one;
  EXPECT_EQ(error_after(2, 137, spoil), one);
}

TEST(BlowUp, ANanVelocityIsCaught) {
  const auto spoil = [](Simulation& sim, std::size_t i) {
    // Past the API's checks (a NaN is refused there), as a damaged state would be.
    Particles spoilt = sim.particles();
    spoilt.omega[i] = std::numeric_limits<double>::quiet_NaN();
    sim.restore_particles(spoilt);
  };
  // NaN spreads to the neighbours through their contacts within the step; the error names the
  // particle with the smallest id among those that went wrong: 42 or a neighbour.
  const std::string one = error_after(1, 42, spoil);
  EXPECT_NE(one.find("step 21: particle "), std::string::npos) << one;
  EXPECT_NE(one.find(" moved too far"), std::string::npos) << one;
  EXPECT_NE(one.find("nan"), std::string::npos) << one;
  const int named = std::stoi(one.substr(one.find("particle ") + 9));
  EXPECT_TRUE(named == 42 || named == 41 || named == 22 || named == 21 || named == 23) << one;
  EXPECT_EQ(error_after(2, 42, spoil), one);
}

TEST(BlowUp, ADeepOverlapNamesBothParticles) {
  // Particle 190 put half a side onto its right-hand neighbour, 191 (same row of the lattice).
  const auto spoil = [](Simulation& sim, std::size_t i) {
    const Vec2 x = sim.particles().position[i];
    sim.place_particle(i, {x.x + 1e-3, x.y}, sim.particles().angle[i]);
  };
  const std::string one = error_after(1, 190, spoil);
  EXPECT_NE(one.find("step 20: overlap too deep"), std::string::npos) << one;
  EXPECT_TRUE(one.find("between particles 190 and 191") != std::string::npos ||
              one.find("between particles 191 and 190") != std::string::npos)
      << one;
  EXPECT_EQ(error_after(2, 190, spoil), one);
}

TEST(BlowUp, ADeepWallOverlapNamesTheParticleAndTheWall) {
  const auto spoil = [](Simulation& sim, std::size_t i) {
    const Vec2 x = sim.particles().position[i];  // most of it in the wall:
    sim.place_particle(i, {sim.walls().position[kLeft] + 2e-4, x.y}, sim.particles().angle[i]);
  };
  const std::string one = error_after(1, 21, spoil);  // 21: first of the second row, at the left
  EXPECT_NE(one.find("overlap too deep"), std::string::npos) << one;
  EXPECT_NE(one.find("particle 21 and the left wall"), std::string::npos) << one;
  EXPECT_EQ(error_after(2, 21, spoil), one);
}

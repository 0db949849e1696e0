// Love-Weber particle stress (analysis/particle_stress): exact for simple loads, compression
// positive, walls included. (In tests/io because the io test target links the analysis layer.)
#include <gtest/gtest.h>

#include "analysis/particle_stress.hpp"
#include "io_scene.hpp"
#include "util/log.hpp"

using namespace polydem;
using namespace polydem::test;

TEST(ParticleStress, TwoEqualOppositeForcesGiveExactUniaxialCompression) {
  // Forces of 3 N pushing in at x = +-0.5 m on a particle of volume 2 m^3:
  // sigma_xx = F L / V = 3 * 1 / 2, nothing else.
  const ParticleContactForce contacts[2] = {{{-3.0, 0.0}, {0.5, 0.0}}, {{3.0, 0.0}, {-0.5, 0.0}}};
  const StressTensor s = love_weber_stress({0.0, 0.0}, 2.0, contacts, 2);
  EXPECT_EQ(s.xx, 1.5);
  EXPECT_EQ(s.yy, 0.0);
  EXPECT_EQ(s.xy, 0.0);
  EXPECT_EQ(s.mean(), 0.75);
  EXPECT_EQ(s.deviator(), 1.5);
}

TEST(ParticleStress, ResultDoesNotDependOnWhereTheParticleSits) {
  // The same load on a particle whose centroid is at (10, -4): only arms matter.
  const ParticleContactForce contacts[2] = {{{0.0, -2.0}, {10.0, -3.0}},
                                            {{0.0, 2.0}, {10.0, -5.0}}};
  const StressTensor s = love_weber_stress({10.0, -4.0}, 4.0, contacts, 2);
  EXPECT_EQ(s.yy, 1.0);  // 2 N * 2 m / 4 m^3
  EXPECT_EQ(s.xx, 0.0);
  EXPECT_EQ(s.xy, 0.0);
}

TEST(ParticleStress, ShearCoupleIsSymmetrised) {
  // Forces +-F along y at x = +-L/2: f (x) arm has only a yx part F L; symmetrised, xy = yx =
  // -F L / (2 V) (compression positive flips the sign).
  const ParticleContactForce contacts[2] = {{{0.0, 4.0}, {0.5, 0.0}}, {{0.0, -4.0}, {-0.5, 0.0}}};
  const StressTensor s = love_weber_stress({0.0, 0.0}, 1.0, contacts, 2);
  EXPECT_EQ(s.xy, -2.0);
  EXPECT_EQ(s.xx, 0.0);
  EXPECT_EQ(s.yy, 0.0);
}

TEST(ParticleStress, SquareSqueezedBetweenWallsCarriesTheWallForce) {
  // A square of side a pressed by the left and right walls with depth d on each side: each wall
  // pushes with F at the centroid of the overlap strip, (a - d) / 2 from the centre, so
  // sigma_xx = F (a - d) / (a^2 t).
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  const double a = 2e-3, d = 1e-5;
  sim.add_shape(square_shape("square", a));
  sim.add_material(sand(0.0));
  sim.add_particle(0, 0, {0.0, 0.0}, 0.0);
  sim.modify_walls([&](Walls& w) {
    w.active = true;
    w.position = {-a / 2 + d, a / 2 - d, -1.0, 1.0};
  });
  sim.setup_forces();
  const double F = sim.walls().force[kRight].x;
  ASSERT_GT(F, 0.0);
  ASSERT_EQ(-sim.walls().force[kLeft].x, F);
  const StressTensor s = particle_stresses(sim)[0];
  EXPECT_NEAR(s.xx, F * (a - d) / (a * a * sim.thickness()), 1e-12 * s.xx);
  EXPECT_NEAR(s.yy, 0.0, 1e-12 * s.xx);
  EXPECT_NEAR(s.xy, 0.0, 1e-12 * s.xx);
  EXPECT_EQ(particle_coordination(sim)[0], 0);  // walls are not counted
}

TEST(ParticleStress, MiddleOfThreeSquaresInARowIsCompressedAlongTheRow) {
  // Three squares overlapping by d along x: the middle one is pushed by two equal opposite
  // contact forces, whose points are a - d apart.
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  const double a = 2e-3, d = 2e-5;
  sim.add_shape(square_shape("square", a));
  sim.add_material(sand(0.0));
  for (int k = -1; k <= 1; ++k) sim.add_particle(0, 0, {k * (a - d), 0.0}, 0.0);
  sim.setup_forces();
  ASSERT_EQ(sim.contacts().touching_count(), 2u);
  double F = 0.0;
  for (std::size_t k = 0; k < sim.contacts().size(); ++k)
    if (sim.contacts().touching[k]) F = sim.contacts().normal_force[k];
  ASSERT_GT(F, 0.0);
  const std::vector<StressTensor> stress = particle_stresses(sim);
  EXPECT_NEAR(stress[1].xx, F * (a - d) / (a * a * sim.thickness()), 1e-9 * stress[1].xx);
  EXPECT_NEAR(stress[1].yy, 0.0, 1e-9 * stress[1].xx);
  EXPECT_NEAR(stress[1].xy, 0.0, 1e-9 * stress[1].xx);
  // The end squares have one contact each: half the moment of the middle one.
  EXPECT_NEAR(stress[0].xx, 0.5 * stress[1].xx, 1e-9 * stress[1].xx);
  EXPECT_EQ(particle_coordination(sim), (std::vector<int>{1, 2, 1}));
}

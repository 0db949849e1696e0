// The dashpots and the Coulomb cap at their limits (manual/physics.md, Damping): with the
// dashpot on the contact's own stiffness a vertex-first and a face-first bounce have the same
// restitution e = exp(-pi zeta / sqrt(1 - zeta^2)); with the cap on the elastic force a block
// sliding on a block under a normal load meets the friction mu N at any sliding speed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "scene.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

double restitution_formula(double zeta) {
  return std::exp(-kPi * zeta / std::sqrt(1.0 - zeta * zeta));
}

// Two 2 mm squares meeting at +-1 m/s, frictionless: face to face, or the left one turned 45
// degrees so that its vertex meets the right one's face (a vertex contact: half as stiff under
// the depth law). Returns the relative speed after / before.
double bounce(bool vertex_first, double zeta, DashpotStiffness stiffness) {
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  sim.add_shape(square_shape("sq", 2e-3));
  sim.add_material({"steel", 7800, 1e8, 5e7, 0.0});
  sim.modify_contact([&](ContactSettings& c) {
    c.damping = Damping::Viscous;
    c.viscous_zeta = zeta;
    c.dashpot = stiffness;
  });
  const double half_diagonal = std::sqrt(2.0) * 1e-3;
  sim.add_particle(0, 0, {vertex_first ? -half_diagonal : -1e-3, 0.0},
                   vertex_first ? kPi / 4 : 0.0);
  sim.add_particle(0, 0, {1e-3 + 1e-6, 0.0}, 0.0);
  sim.set_particle_motion(0, {1.0, 0.0}, 0.0);
  sim.set_particle_motion(1, {-1.0, 0.0}, 0.0);
  sim.set_timestep_auto(0.01);  // the dashpot sees the velocity half a step late
  const Particles& p = sim.particles();
  bool touched = false;
  for (int chunk = 0; chunk < 200; ++chunk) {
    sim.run(100);
    const bool touching = sim.contacts().touching_count() > 0;
    if (touched && !touching) break;
    touched = touched || touching;
  }
  return (p.velocity[1].x - p.velocity[0].x) / 2.0;
}

}  // namespace

TEST(ContactDamping, VertexFirstAndFaceFirstBouncesHaveTheRestitutionOfTheDampingRatio) {
  for (double zeta : {0.1, 0.3, 0.5}) {
    const double expected = restitution_formula(zeta);
    const double face = bounce(false, zeta, DashpotStiffness::Contact);
    const double vertex = bounce(true, zeta, DashpotStiffness::Contact);
    const double vertex_nominal = bounce(true, zeta, DashpotStiffness::Nominal);
    std::printf("  zeta %.1f: e formula %.4f, face %.4f, vertex %.4f (nominal dashpot %.4f)\n",
                zeta, expected, face, vertex, vertex_nominal);
    EXPECT_NEAR(face, expected, 0.02 * expected) << "zeta " << zeta;
    EXPECT_NEAR(vertex, expected, 0.02 * expected) << "zeta " << zeta;
    // On the nominal stiffness kn the vertex contact's ratio is sqrt(2) zeta: what the contact
    // stiffness corrects (a gap of 12% at 0.1, 38% at 0.3).
    EXPECT_LT(vertex_nominal, 0.9 * expected) << "zeta " << zeta;
  }
}

namespace {

// A 2 mm square block pressed by a body force m g (g = 1e4 m/s^2: N = 106 N) onto a 20 x 2 mm
// block held still, dragged along it at `speed` (its angle held, its vertical motion free), under
// viscous damping 0.3. Returns the mean friction force over the last half of the run / mu N.
double friction_ratio(double speed, CoulombCap cap) {
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  sim.add_shape(make_shape("slab", {{0, 0}, {20e-3, 0}, {20e-3, 2e-3}, {0, 2e-3}}));
  sim.add_shape(square_shape("block", 2e-3));
  const double mu = 0.5, g = 1e4, kn = 2e8;
  sim.add_material({"sand", 2650, kn, 1e8, mu});
  sim.modify_contact([&](ContactSettings& c) {
    c.damping = Damping::Viscous;
    c.viscous_zeta = 0.3;
    c.coulomb = cap;
  });
  sim.set_gravity({0.0, -g});
  sim.add_particle(0, 0, {0.0, 0.0}, 0.0);
  sim.add_particle(1, 0, {-5e-3, 2e-3}, 0.0);
  const double m = sim.particles().mass[1];
  const double load = m * g;
  sim.place_particle(1, {-5e-3, 2e-3 - load / kn}, 0.0);  // at the static overlap
  sim.set_timestep_auto(0.1);
  const Particles& p = sim.particles();
  const int steps = 3000;
  double sum = 0.0;
  int counted = 0;
  for (int step = 0; step < steps; ++step) {
    sim.place_particle(0, {0.0, 0.0}, 0.0);  // held: no drift under the body force either
    sim.set_particle_motion(0, {}, 0.0);
    sim.set_particle_motion(1, {speed, p.velocity[1].y}, 0.0);
    if (p.angle[1] != 0.0) sim.place_particle(1, p.position[1], 0.0);
    sim.run(1);
    if (step >= steps / 2) {
      const ContactList& c = sim.contacts();
      for (std::size_t k = 0; k < c.size(); ++k)
        if (c.touching[k]) sum += std::fabs(c.force[k].x);
      ++counted;
    }
  }
  return sum / counted / (mu * load);
}

}  // namespace

TEST(ContactDamping, FrictionCappedOnTheElasticForceIsMuNAtEverySlidingSpeed) {
  for (double speed : {1e-3, 1e-2, 1e-1, 1.0}) {
    const double elastic = friction_ratio(speed, CoulombCap::Elastic);
    const double total = friction_ratio(speed, CoulombCap::Total);
    std::printf("  %6.3f m/s: friction / mu N %.5f (cap on the elastic force), %.5f (total)\n",
                speed, elastic, total);
    EXPECT_NEAR(elastic, 1.0, 0.01) << speed << " m/s";
  }
}

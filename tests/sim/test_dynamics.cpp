// Closed-form checks of the engine (manual/physics.md, Closed-form checks): elastic and viscous
// bounces, Newton's third law, rotation covariance, a column's base reaction, Coulomb sliding.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/measure.hpp"
#include "scene.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Bounce {
  double v_before = 0.0;
  double v_after = 0.0;
  double ke_before = 0.0;
  double ke_after = 0.0;
  double px_max = 0.0;
};

// Two 2 mm squares meeting face to face at +-v (the collision deck).
Bounce bounce(Damping damping, double zeta, double safety) {
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  sim.add_shape(square_shape("sq", 2e-3));
  sim.add_material({"steel", 7800, 1e8, 5e7, 0.0});
  sim.modify_contact([&](ContactSettings& c) {
    c.damping = damping;
    c.viscous_zeta = zeta;
  });
  sim.add_particle(0, 0, {0.0, 0.0}, 0.0);
  sim.add_particle(0, 0, {3e-3, 0.0}, 0.0);
  sim.set_particle_motion(0, {1.0, 0.0}, 0.0);
  sim.set_particle_motion(1, {-1.0, 0.0}, 0.0);
  sim.set_timestep_auto(safety);
  Bounce b;
  b.v_before = 2.0;
  b.ke_before = kinetic_energy(sim);
  const long steps = static_cast<long>(1000 / safety);
  for (int k = 0; k < 40; ++k) {
    sim.run(steps / 40);
    b.px_max = std::max(b.px_max, std::fabs(momentum(sim).x));
  }
  b.v_after = sim.particles().velocity[1].x - sim.particles().velocity[0].x;
  b.ke_after = kinetic_energy(sim);
  return b;
}

}  // namespace

TEST(Dynamics, UndampedFaceToFaceBounceConservesEnergyAndMomentum) {
  const Bounce b = bounce(Damping::None, 0.0, 0.05);  // the collision deck's step
  EXPECT_GT(b.v_after, 0.0) << "the squares must have separated";
  EXPECT_NEAR(b.ke_after / b.ke_before, 1.0, 0.01);
  EXPECT_LT(b.px_max, 1e-12);
}

TEST(Dynamics, BounceRestitutionMatchesDampingRatio) {
  // The dashpot sees the velocity half a step late (central differences): a step of 1/100
  // of the critical one resolves the contact well enough for zeta up to 0.5.
  for (double zeta : {0.1, 0.3, 0.5}) {
    const Bounce b = bounce(Damping::Viscous, zeta, 0.01);
    const double expected = std::exp(-kPi * zeta / std::sqrt(1.0 - zeta * zeta));
    EXPECT_NEAR(b.v_after / b.v_before, expected, 0.02 * expected) << "zeta " << zeta;
  }
}

TEST(Dynamics, ContactForcesObeyNewtonsThirdLaw) {
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  overlapping_cloud(sim, 400, 0.03, 11);
  sim.set_max_depth_ratio_allowed(1e300);  // a random cloud overlaps deeply on purpose
  sim.setup_forces();
  ASSERT_GT(sim.contacts().touching_count(), 200u);
  Vec2 total;
  double moment = 0.0;
  double scale = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) {
    total += sim.particles().force[i];
    moment +=
        sim.particles().torque[i] + cross(sim.particles().position[i], sim.particles().force[i]);
    scale += norm(sim.particles().force[i]);
  }
  EXPECT_LT(norm(total), 1e-12 * scale);
  EXPECT_LT(std::fabs(moment), 1e-12 * scale * 0.03);
}

TEST(Dynamics, RotatingTheConfigurationRotatesEveryForce) {
  const double angle = 0.7;
  Log log;
  log.set_screen(false);
  Simulation a(log);
  overlapping_cloud(a, 300, 0.03, 5);
  Simulation b(log);
  overlapping_cloud(b, 300, 0.03, 5);
  a.set_max_depth_ratio_allowed(1e300);
  b.set_max_depth_ratio_allowed(1e300);
  for (std::size_t i = 0; i < b.particles().size(); ++i) {
    const Particles& p = b.particles();
    b.place_particle(i, rotate(p.position[i], angle), p.angle[i] + angle);
    b.set_particle_motion(i, rotate(p.velocity[i], angle), p.omega[i]);
  }
  a.setup_forces();
  b.setup_forces();
  ASSERT_GT(a.contacts().touching_count(), 100u);
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    const Vec2 expected = rotate(a.particles().force[i], angle);
    const double tol = 1e-9 * (norm(a.particles().force[i]) + 1e-3);
    EXPECT_NEAR(b.particles().force[i].x, expected.x, tol);
    EXPECT_NEAR(b.particles().force[i].y, expected.y, tol);
    EXPECT_NEAR(b.particles().torque[i], a.particles().torque[i],
                1e-9 * (std::fabs(a.particles().torque[i]) + 1e-6));
  }
}

TEST(Dynamics, SettledColumnBaseReactionEqualsWeight) {
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  for (Shape& s : study_shapes()) sim.add_shape(s);
  // Soft grains: a longer time step, so that the fall and the settling take fewer steps; the
  // base reaction does not depend on the stiffness.
  sim.add_material({"soft", 2650, 2e6, 1e6, 0.5});
  sim.modify_contact([&](ContactSettings& c) {
    c.damping = Damping::Local;
    c.local_alpha = 0.7;
  });
  sim.modify_walls([&](Walls& w) {
    w.active = true;
    w.position = {0.0, 0.012, 0.0, 0.05};
  });
  sim.modify_walls([&](Walls& w) {
    w.friction = 0.0;
  });  // frictionless side walls carry no weight (no silo effect)
  sim.set_gravity({0.0, -9.81});
  Random rng(3);
  double weight = 0.0;
  for (int row = 0; row < 8; ++row)
    for (int col = 0; col < 3; ++col) {
      sim.add_particle(static_cast<int>(rng.uniform() * 9), 0,
                       {0.002 + 0.004 * col, 0.003 + 0.004 * row}, rng.uniform(0, 6.28));
      weight += sim.particles().mass.back() * 9.81;
    }
  sim.set_timestep_auto(0.1);
  // Settled: kinetic energy 1e-7 of the potential energy scale weight * height.
  const double settled = 1e-7 * weight * 0.02;
  for (int chunk = 0; chunk < 30 && !(chunk > 5 && kinetic_energy(sim) < settled); ++chunk)
    sim.run(20000);
  EXPECT_LT(kinetic_energy(sim), settled);
  EXPECT_NEAR(sim.walls().force[kBottom].y, -weight, 0.01 * weight);
}

namespace {

// A 2 mm square block resting on the frictional bottom wall, pushed sideways by the x part of
// "gravity" (force m gx) while the y part presses it down (normal force m |gy|).
struct Slide {
  double displacement = 0.0;
  double acceleration = 0.0;
  double speed = 0.0;
};

Slide slide(double gx, double gy, double mu, Damping damping, int steps) {
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  sim.add_shape(square_shape("block", 2e-3));
  sim.add_material({"block", 2650, 2e8, 1e8, mu});
  sim.modify_contact([&](ContactSettings& c) {
    c.damping = damping;
    c.viscous_zeta = 0.5;
    c.local_alpha = 0.7;
  });
  sim.modify_walls([&](Walls& w) {
    w.active = true;
    w.position = {-1.0, 1.0, 0.0, 1.0};
    w.friction = mu;
  });
  sim.set_gravity({gx, gy});
  sim.add_particle(0, 0, {0.0, 1e-3}, 0.0);
  // Start at the static overlap depth m g / kn, so that the block does not bounce.
  const double m = sim.particles().mass[0];
  sim.place_particle(0, {0.0, 1e-3 - m * std::fabs(gy) / 2e8}, 0.0);
  sim.set_timestep_auto(0.1);
  const double x0 = sim.particles().position[0].x;
  sim.run(steps / 2);
  const double v_mid = sim.particles().velocity[0].x;
  const double t_mid = sim.time();
  sim.run(steps / 2);
  Slide s;
  s.displacement = sim.particles().position[0].x - x0;
  s.speed = sim.particles().velocity[0].x;
  s.acceleration = (s.speed - v_mid) / (sim.time() - t_mid);
  return s;
}

}  // namespace

TEST(Dynamics, BlockPushedBelowCoulombLimitSticks) {
  const double mu = 0.5;
  // Local damping brings the block to rest on its tangential spring.
  const Slide s = slide(0.3 * 9.81, -9.81, mu, Damping::Local, 40000);
  // Only the elastic creep of the tangential spring, of order m gx / ks (nanometres), while
  // the same push above the limit moves the block by millimetres.
  const double m = 2650 * 4e-6;
  EXPECT_LT(std::fabs(s.displacement), 10.0 * m * 0.3 * 9.81 / 1e8);
  EXPECT_LT(std::fabs(s.speed), 1e-6);
}

TEST(Dynamics, BlockPushedAboveCoulombLimitAcceleratesAtNetForceOverMass) {
  const double mu = 0.5;
  const Slide s = slide(0.8 * 9.81, -9.81, mu, Damping::Viscous, 40000);
  const double expected = (0.8 - mu) * 9.81;
  EXPECT_NEAR(s.acceleration, expected, 0.01 * expected);
}

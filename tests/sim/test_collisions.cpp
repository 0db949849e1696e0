// Elastic collisions of polygon pairs beyond the head-on case (manual/physics.md, Contact law):
// frictionless, undamped pairs of squares, triangles and the study's shapes meet at random
// offsets, angles and spins. The energy law's forces derive from an energy of the overlap area,
// so the kinetic energy after a collision equals the one before to the integrator's accuracy;
// the depth and area laws' do not (their figures are printed). Every law conserves the angular
// momentum: the two forces of a contact are opposite and act on one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "analysis/measure.hpp"
#include "scene.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

struct Configuration {
  int shape_a = 0, shape_b = 0;
  double offset = 0.0;  // of b across the line of approach (m)
  double angle_a = 0.0, angle_b = 0.0;
  double spin_a = 0.0, spin_b = 0.0;  // rad/s
};

struct Outcome {
  bool touched = false;
  bool separated = false;
  double energy_ratio = 1.0;          // kinetic energy after / before
  double angular_momentum_error = 0;  // |L after - L before| / sum of |m x v| + |I w| before
};

// Angular momentum about the origin, and the sum of its terms' magnitudes (the scale of its
// round-off). The state between steps (x_n, v_{n-1/2}) keeps it exactly under forces that are
// opposite and collinear: a kick adds dt sum (x_n x F + (c - x_n) x F) = 0, a drift nothing.
double angular_momentum(const Particles& p, double* scale) {
  double total = 0.0, magnitude = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double orbit = p.mass[i] * cross(p.position[i], p.velocity[i]);
    const double spin = p.inertia[i] * p.omega[i];
    total += orbit + spin;
    magnitude += std::fabs(orbit) + std::fabs(spin);
  }
  if (scale) *scale = magnitude;
  return total;
}

// Two grains 10 um beyond each other's bounding circles approach along x at 1 m/s each; the run
// ends once they have touched and their bounding circles are apart and receding.
Outcome collide(const std::vector<Shape>& shapes, const Configuration& c, NormalLaw law,
                double safety) {
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  for (const Shape& s : shapes) sim.add_shape(s);
  sim.add_material({"grain", 2650, 2e8, 1e8, 0.0});
  sim.modify_contact([&](ContactSettings& s) { s.normal = law; });
  const double ra = shapes[c.shape_a].radius, rb = shapes[c.shape_b].radius;
  sim.add_particle(c.shape_a, 0, {-ra - 5e-6, 0.0}, c.angle_a);
  sim.add_particle(c.shape_b, 0, {rb + 5e-6, c.offset}, c.angle_b);
  sim.set_particle_motion(0, {1.0, 0.0}, c.spin_a);
  sim.set_particle_motion(1, {-1.0, 0.0}, c.spin_b);
  sim.set_timestep_auto(safety);
  const Particles& p = sim.particles();
  Outcome out;
  const double energy_before = kinetic_energy(sim);
  double scale = 0.0;
  const double momentum_before = angular_momentum(p, &scale);
  const long chunk = std::max(1L, static_cast<long>(1.0 / safety));
  for (long steps = 0; steps < 400000 && !out.separated; steps += chunk) {
    sim.run(chunk);
    const bool touching = sim.contacts().touching_count() > 0;
    out.touched = out.touched || touching;
    const Vec2 d = p.position[1] - p.position[0];
    const bool apart = norm(d) > ra + rb && dot(d, p.velocity[1] - p.velocity[0]) > 0.0;
    out.separated = out.touched && !touching && apart;
  }
  out.energy_ratio = kinetic_energy(sim) / energy_before;
  out.angular_momentum_error = std::fabs(angular_momentum(p, nullptr) - momentum_before) / scale;
  return out;
}

// The configurations of one family: `count` that touch, drawn from a seeded generator (offsets
// up to 0.6 of the reach, any angles, spins up to 300 rad/s).
std::vector<Configuration> configurations(const std::vector<Shape>& shapes, unsigned seed,
                                          int count) {
  Random rng(seed);
  std::vector<Configuration> out;
  const int kinds = static_cast<int>(shapes.size());
  while (static_cast<int>(out.size()) < count) {
    Configuration c;
    c.shape_a = std::min(kinds - 1, static_cast<int>(rng.uniform() * kinds));
    c.shape_b = std::min(kinds - 1, static_cast<int>(rng.uniform() * kinds));
    const double reach = shapes[c.shape_a].radius + shapes[c.shape_b].radius;
    c.offset = rng.uniform(-0.6, 0.6) * reach;
    c.angle_a = rng.uniform(0.0, 6.283185307179586);
    c.angle_b = rng.uniform(0.0, 6.283185307179586);
    c.spin_a = rng.uniform(-300.0, 300.0);
    c.spin_b = rng.uniform(-300.0, 300.0);
    out.push_back(c);
  }
  return out;
}

struct Family {
  const char* name;
  std::vector<Shape> shapes;
  unsigned seed;
};

std::vector<Family> families() {
  return {{"squares", {square_shape("square", 2e-3)}, 11},
          {"triangles", {make_regular_shape("triangle", 3, 2e-3 / std::sqrt(3.0))}, 12},
          {"study shapes", study_shapes(), 13}};
}

struct Spread {
  double lowest = 1.0, highest = 1.0, worst_momentum = 0.0;
  int touched = 0, count = 0;
};

Spread spread(const Family& family, NormalLaw law, double safety, int count) {
  Spread s;
  for (const Configuration& c : configurations(family.shapes, family.seed, count)) {
    const Outcome o = collide(family.shapes, c, law, safety);
    EXPECT_TRUE(!o.touched || o.separated) << family.name << ": a pair did not separate";
    ++s.count;
    if (!o.touched) continue;
    ++s.touched;
    s.lowest = std::min(s.lowest, o.energy_ratio);
    s.highest = std::max(s.highest, o.energy_ratio);
    s.worst_momentum = std::max(s.worst_momentum, o.angular_momentum_error);
  }
  std::printf(
      "  %-12s %-6s safety %.3f: %d of %d touched, KE after/before %.5f to %.5f, "
      "angular momentum %.1e\n",
      family.name, normal_law_name(law), safety, s.touched, s.count, s.lowest, s.highest,
      s.worst_momentum);
  return s;
}

constexpr int kConfigurations = 55;           // per family; a few miss each other
constexpr double kSafeties[] = {0.05, 0.01};  // of the critical step: the collision deck's, a fifth

void expect_energy_law_conserves(const Family& family) {
  for (double safety : kSafeties) {
    const Spread s = spread(family, NormalLaw::Energy, safety, kConfigurations);
    EXPECT_GE(s.touched, 50) << family.name;
    EXPECT_NEAR(s.lowest, 1.0, 1e-3) << family.name << " at " << safety;
    EXPECT_NEAR(s.highest, 1.0, 1e-3) << family.name << " at " << safety;
    EXPECT_LT(s.worst_momentum, 1e-9) << family.name << " at " << safety;
  }
}

}  // namespace

TEST(Collisions, EnergyLawConservesKineticEnergyInFrictionlessCollisionsOfSquares) {
  expect_energy_law_conserves(families()[0]);
}

TEST(Collisions, EnergyLawConservesKineticEnergyInFrictionlessCollisionsOfTriangles) {
  expect_energy_law_conserves(families()[1]);
}

TEST(Collisions, EnergyLawConservesKineticEnergyInFrictionlessCollisionsOfStudyShapes) {
  expect_energy_law_conserves(families()[2]);
}

// The same collisions under the depth and area laws, at the collision deck's step (their
// figures do not move with the step): the angular momentum is kept, the energy is not (the
// force kn A / chord or kn A at the overlap's centroid is no energy's gradient). The test
// asserts the gap that the energy law closes, so that the configurations do probe it.
TEST(Collisions, DepthAndAreaLawsGainOrLoseEnergyInOffsetAndSpinningCollisions) {
  for (NormalLaw law : {NormalLaw::Depth, NormalLaw::Area}) {
    double worst = 0.0;
    for (const Family& family : families()) {
      const Spread s = spread(family, law, kSafeties[0], kConfigurations);
      EXPECT_LT(s.worst_momentum, 1e-9) << family.name;
      worst = std::max({worst, 1.0 - s.lowest, s.highest - 1.0});
    }
    EXPECT_GT(worst, 1e-2) << normal_law_name(law);
  }
}

// Soil measurements (analysis/soil.hpp): fabric anisotropy of a synthetic normal set,
// principal stresses, and the Love-Weber stress of a lattice against the walls.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/soil.hpp"
#include "analysis/thermo.hpp"
#include "boundary/servo.hpp"
#include "sim/scene.hpp"

using namespace polydem;

namespace {
constexpr double kPi = 3.14159265358979323846;

// N normals at the quantiles of E(theta) = (1 + a cos 2(theta - tc)) / (2 pi) on [0, 2 pi).
std::vector<Vec2> synthetic_normals(int n, double a, double tc) {
  std::vector<Vec2> out;
  auto cdf = [&](double t) {
    return (t + 0.5 * a * (std::sin(2 * (t - tc)) + std::sin(2 * tc))) / (2 * kPi);
  };
  for (int k = 0; k < n; ++k) {
    const double target = (k + 0.5) / n;
    double lo = 0.0, hi = 2 * kPi;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (cdf(mid) < target ? lo : hi) = mid;
    }
    const double t = 0.5 * (lo + hi);
    out.push_back({std::cos(t), std::sin(t)});
  }
  return out;
}
}  // namespace

TEST(Fabric, AnisotropyOfSyntheticNormalDistributionIsRecovered) {
  for (double a : {0.0, 0.2, 0.5}) {
    for (double tc : {0.0, 0.4, 1.3}) {
      EXPECT_NEAR(fabric_anisotropy(synthetic_normals(4000, a, tc)), a, 2e-3)
          << "a " << a << " theta_c " << tc;
    }
  }
}

TEST(Fabric, AllNormalsAlongOneLineGiveTwo) {
  // E concentrated on one axis: F = diag(1, 0), a = 2 (the largest value).
  EXPECT_NEAR(fabric_anisotropy({{1, 0}, {-1, 0}, {1, 0}}), 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(fabric_anisotropy({}), 0.0);
}

TEST(SoilStress, PrincipalStressesOfRotatedTensor) {
  // s1 = 300, s3 = 100 rotated by 30 degrees.
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  Stress2 t{300 * c * c + 100 * s * s, 300 * s * s + 100 * c * c, (300 - 100) * c * s};
  const PrincipalStresses p = principal_stresses(t);
  EXPECT_NEAR(p.s1, 300.0, 1e-9);
  EXPECT_NEAR(p.s3, 100.0, 1e-9);
}

TEST(SoilStress, LoveWeberOfSquareChainEqualsWallStress) {
  // A row of n squares of side a pressed face to face between the left and right walls, each
  // overlap `depth` deep: every contact carries kn depth, the wall stress is kn depth / H and the
  // Love-Weber sum is n kn depth pitch / (W H), equal up to pitch n / W = 1 + O(depth / (n a)).
  // (A 2D lattice would also overlap at the diagonal corners: not a static state.)
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  const double a = 2e-3, depth = 1e-5;
  sim.add_shape(test::square_shape("sq", a));
  sim.add_material({"m", 2650, 1e8, 5e7, 0.0});
  const int n = 4;
  const double pitch = a - depth;
  for (int i = 0; i < n; ++i) sim.add_particle(0, 0, {(i + 0.5) * pitch, 0.0}, 0.0);
  sim.modify_walls([&](Walls& w) { w.active = true; });
  const double off = 0.5 * pitch - 0.5 * a + depth;  // inside the outer faces by `depth`
  sim.modify_walls([&](Walls& w) { w.position = {off, n * pitch - off, -2 * a, 2 * a}; });
  sim.setup_forces();
  const double sx = pair_stress(sim.walls(), kPairX, 1.0);
  EXPECT_NEAR(sx, 1e8 * depth / (4 * a), 1e-6 * sx);
  const Stress2 lw = love_weber_stress(sim);
  EXPECT_NEAR(lw.xx / sx, 1.0, 0.01);
  EXPECT_NEAR(lw.yy / sx, 0.0, 1e-9);
  EXPECT_NEAR(lw.xy / sx, 0.0, 1e-9);
  double e = 0.0;
  ASSERT_TRUE(thermo_value(sim, "e", e));
  EXPECT_NEAR(e, (sim.walls().area() - n * a * a) / (n * a * a), 1e-9);
}

TEST(SoilStress, StrainsAndPorePressureAreZeroBeforeAnyShear) {
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  sim.modify_walls([&](Walls& w) {
    w.active = true;
    w.position = {0, 1, 0, 1};
  });
  for (const char* k : {"ea", "el", "ev", "u", "inertial"}) {
    double v = 1.0;
    ASSERT_TRUE(thermo_value(sim, k, v)) << k;
    EXPECT_EQ(v, 0.0) << k;
  }
}

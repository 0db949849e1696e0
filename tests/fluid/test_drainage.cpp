// The drainage number's equalisation time (fluid/drainage.hpp; manual/physics.md, The drainage
// number): the closed form of a uniform chain and grid, and the decay of a real network's
// slowest pattern under the step's own implicit flow.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fluid/drainage.hpp"
#include "fluid/packing.hpp"
#include "fluid/pore_network.hpp"
#include "fluid/study_water.hpp"
#include "util/constants.hpp"

using namespace polydem;

namespace {

// nx by ny pores on a unit grid, every pipe of conductance c, every pore of storage s.
struct Grid {
  FlowLinks links;
  std::vector<double> storage;
  std::vector<Vec2> centres;
};

Grid grid(int nx, int ny, double c, double s) {
  Grid g;
  const auto index = [nx](int i, int j) { return j * nx + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      g.centres.push_back({1.0 * i, 1.0 * j});
      g.storage.push_back(s);
      if (i + 1 < nx) g.links.pipe_pores.push_back({index(i, j), index(i + 1, j)});
      if (j + 1 < ny) g.links.pipe_pores.push_back({index(i, j), index(i, j + 1)});
    }
  g.links.pores = g.storage.size();
  g.links.pipe_conductance.assign(g.links.pipe_pores.size(), c);
  return g;
}

}  // namespace

// A chain of N equal pores: L phi = lambda M phi has lambda_2 = 2 (c Kw / s) (1 - cos(pi / N)),
// the mode cos(pi (i + 1/2) / N). The estimate is that from above (a Rayleigh quotient), equal
// to it within the smoothing's reach; on a grid the longer side sets it.
TEST(Drainage, UniformChainAndGridGiveTheClosedFormSlowestRate) {
  const double c = 3e-12, s = 2e-7, kw = 2.2e9;
  for (int n : {2, 5, 20, 60}) {
    const Grid g = grid(n, 1, c, s);
    const double exact = 2.0 * c * kw / s * (1.0 - std::cos(kPi / n));
    const EqualisationMode mode = slowest_equalisation(g.links, g.storage, kw, g.centres);
    EXPECT_GE(mode.rate, exact * (1.0 - 1e-12)) << n;
    EXPECT_NEAR(mode.rate, exact, 1e-4 * exact) << n;
    EXPECT_NEAR(mode.time(), 1.0 / exact, 1e-4 / exact) << n;
    for (int i = 0; i < n; ++i)
      EXPECT_NEAR(mode.shape[i], std::cos(kPi * (i + 0.5) / n) / std::cos(kPi * 0.5 / n), 2e-2)
          << n << " pore " << i;
  }
  for (auto [nx, ny] : {std::pair{12, 30}, std::pair{30, 12}}) {
    const Grid g = grid(nx, ny, c, s);
    const double exact = 2.0 * c * kw / s * (1.0 - std::cos(kPi / std::max(nx, ny)));
    const EqualisationMode mode = slowest_equalisation(g.links, g.storage, kw, g.centres);
    EXPECT_NEAR(mode.rate, exact, 1e-3 * exact) << nx << "x" << ny;
  }
  // Twice the water's stiffness, twice as fast; pipes 16 times wider (d^4), 16 times faster.
  const Grid g = grid(20, 1, c, s);
  const double base = slowest_equalisation(g.links, g.storage, kw, g.centres).rate;
  EXPECT_NEAR(slowest_equalisation(g.links, g.storage, 2.0 * kw, g.centres).rate, 2.0 * base,
              1e-9 * base);
  Grid wide = g;
  for (double& k : wide.links.pipe_conductance) k *= 16.0;
  EXPECT_NEAR(slowest_equalisation(wide.links, wide.storage, kw, wide.centres).rate, 16.0 * base,
              1e-9 * base);
  // No pipes, or one pore: nothing evens out, and no division by zero.
  Grid lone = grid(1, 1, c, s);
  EXPECT_EQ(slowest_equalisation(lone.links, lone.storage, kw, lone.centres).rate, 0.0);
  Grid cut = g;
  cut.links.pipe_pores.clear();
  cut.links.pipe_conductance.clear();
  EXPECT_EQ(slowest_equalisation(cut.links, cut.storage, kw, cut.centres).rate, 0.0);
  // The flow pressure Kw R t_eq is the pipes' and the rate's: the same for any Kw.
  const double t1 = slowest_equalisation(g.links, g.storage, kw, g.centres).time();
  const double t2 = slowest_equalisation(g.links, g.storage, 100.0 * kw, g.centres).time();
  EXPECT_NEAR(flow_pressure(t2, 100.0 * kw, 0.5), flow_pressure(t1, kw, 0.5),
              1e-9 * flow_pressure(t1, kw, 0.5));
  EXPECT_NEAR(flow_pressure(t1, kw, -0.5), 0.5 * kw * t1, 1e-15 * kw * t1);
  EXPECT_EQ(flow_pressure(std::numeric_limits<double>::infinity(), kw, 1.0), 0.0);
  EXPECT_EQ(drainage_number(1.0, 0.0), 0.0);
  EXPECT_NEAR(drainage_number(0.02, 1.0), 2.0, 1e-15);
}

// The dense 250-grain sample's network, grains frozen, pressures set to u0 plus its slowest
// pattern: the step's own implicit flow (backward Euler) makes the pattern's amplitude (its
// M-weighted projection) decay as (1 + lambda dt)^-n, lambda the estimate; the spread follows.
TEST(Drainage, ARealNetworksSlowestPatternDecaysAtTheEstimatedRate) {
  test::Scene s = test::dense_packing();
  PoreNetworkSettings water = test::study_water();
  water.tolerance = 1e-9;
  PoreNetwork net(water);
  net.start(s.particles, s.shapes, s.walls);
  const EqualisationMode mode = slowest_equalisation(net, s.particles, s.walls);
  ASSERT_GT(mode.rate, 0.0);
  const std::size_t n = net.pore_count();
  ASSERT_EQ(mode.shape.size(), n);
  const double amplitude = 50e3;  // Pa
  std::vector<double> u(n);
  for (std::size_t i = 0; i < n; ++i) u[i] = water.u0 + amplitude * mode.shape[i];
  net.set_pressure(u);
  const auto projection = [&] {
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      num += net.storage()[i] * (net.pressure()[i] - water.u0) * mode.shape[i];
      den += net.storage()[i] * mode.shape[i] * mode.shape[i];
    }
    return num / den;
  };
  const double a0 = projection();
  EXPECT_NEAR(a0, amplitude, 1e-6 * amplitude);
  const double spread0 = pressure_spread(net);
  EXPECT_GT(spread0, 0.1 * amplitude);
  const double dt = 0.05 * mode.time();
  for (int step = 1; step <= 40; ++step) {
    ASSERT_FALSE(net.advance(s.particles, s.walls, dt));
    const double expected = a0 * std::pow(1.0 + mode.rate * dt, -step);
    EXPECT_NEAR(projection(), expected, 1e-3 * expected) << "step " << step;
  }
  // Two time constants: the spread has fallen with the pattern.
  EXPECT_NEAR(pressure_spread(net) / spread0, std::pow(1.0 + mode.rate * dt, -40), 0.05);
}

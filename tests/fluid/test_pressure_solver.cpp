// The implicit pressure update: closed forms of manual/physics.md (Closed-form checks) (two pores
// and one pipe), exact water balance with drains, and agreement of the two solvers.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/pressure_solver.hpp"
#include "util/random.hpp"

using namespace polydem;

namespace {

constexpr double kKw = 2.2e9;
const std::array<double, kWallCount> kNoDrain{};

FlowLinks two_pores(double conductance) {
  FlowLinks links;
  links.pores = 2;
  links.pipe_pores = {{0, 1}};
  links.pipe_conductance = {conductance};
  return links;
}

// A chain of n pores, pipes of random conductance, pore 0 drained to the left reservoir and
// pore n-1 to the right one.
FlowLinks chain(int n, unsigned seed) {
  Random rng(seed);
  FlowLinks links;
  links.pores = static_cast<std::size_t>(n);
  for (int i = 0; i + 1 < n; ++i) {
    links.pipe_pores.push_back({i, i + 1});
    links.pipe_conductance.push_back(rng.uniform(0.5e-9, 2e-9));
  }
  // A few cross links so that the graph is not a tree.
  for (int i = 0; i + 5 < n; i += 7) {
    links.pipe_pores.push_back({i, i + 5});
    links.pipe_conductance.push_back(rng.uniform(0.5e-9, 2e-9));
  }
  links.drain_pore = {0, n - 1};
  links.drain_side = {kLeft, kRight};
  links.drain_conductance = {1e-9, 2e-9};
  return links;
}

double water(const std::vector<double>& v, const std::vector<double>& u) {
  double w = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) w += v[i] * (1.0 + u[i] / kKw);
  return w;
}

}  // namespace

// Backward Euler on two pores: d' = d / (1 + dt/tau) exactly, tau = 1 / (Kw C (1/V1 + 1/V2)),
// and V1 u1 + V2 u2 is conserved. Against exp(-t/tau): at dt = tau/100 within 1% of the
// initial difference (the scheme's error is about (dt / 2 tau) (t / tau) exp(-t / tau)); at
// dt >= tau the scheme is first-order inaccurate in time (it damps too slowly, never
// oscillates) but stable; at dt = 100 tau both are below 1% of the initial difference.
TEST(PressureSolver, TwoPoresOnePipeDecayAsTheClosedForm) {
  const double v1 = 3e-7, v2 = 1e-7, c = 1e-9;
  const double tau = 1.0 / (kKw * c * (1.0 / v1 + 1.0 / v2));
  for (SolverKind kind : {SolverKind::kKeptFactor, SolverKind::kCholesky}) {
    for (double ratio : {0.01, 0.1, 1.0, 10.0, 100.0}) {
      PressureSolver solver(kind, 1e-9);
      solver.set_links(two_pores(c));
      const std::vector<double> v{v1, v2};
      std::vector<double> u{2.0e5, 1.0e4};
      const double d0 = u[0] - u[1];
      const double moment0 = v1 * u[0] + v2 * u[1];
      const double dt = ratio * tau;
      const int steps = std::max(1, static_cast<int>(std::lround(3.0 / ratio)));
      double worst_exp = 0.0;
      for (int n = 1; n <= steps; ++n) {
        std::array<double, kWallCount> flow{};
        solver.step(v, v, v, v, u, kKw, dt, kNoDrain, flow);
        const double d = u[0] - u[1];
        EXPECT_NEAR(d / d0, std::pow(1.0 + ratio, -n), 1e-10) << ratio << " " << n;
        EXPECT_NEAR(v1 * u[0] + v2 * u[1], moment0, 1e-14 * moment0);
        worst_exp = std::max(worst_exp, std::fabs(d / d0 - std::exp(-n * ratio)));
      }
      if (ratio <= 0.01) EXPECT_LT(worst_exp, 0.01);
      if (ratio >= 100.0) EXPECT_LT(worst_exp, 0.01);
    }
  }
}

TEST(PressureSolver, WaterBalanceWithDrainsHoldsToRoundOffAndSolversAgree) {
  const int n = 300;
  PressureSolver cg(SolverKind::kKeptFactor, 1e-6), direct(SolverKind::kCholesky);
  cg.set_links(chain(n, 1));
  direct.set_links(chain(n, 1));
  Random rng(2);
  std::vector<double> v(n), u(n);
  for (int i = 0; i < n; ++i) {
    v[i] = rng.uniform(0.5e-7, 3e-7);
    u[i] = rng.uniform(0.0, 2e5);
  }
  std::vector<double> u_direct = u;
  const std::array<double, kWallCount> drains{5e4, 1e5, 0.0, 0.0};
  const double dt = 1e-7;
  double outflow = 0.0;
  const double w0 = water(v, u);
  for (int step = 0; step < 50; ++step) {
    // Volumes change a little every step, as they do under the grains.
    std::vector<double> next(v);
    for (double& x : next) x *= 1.0 + rng.uniform(-1e-5, 1e-5);
    std::array<double, kWallCount> flow{}, flow_direct{};
    const double before = water(v, u);
    const SolveReport report = cg.step(v, next, v, next, u, kKw, dt, drains, flow);
    direct.step(v, next, v, next, u_direct, kKw, dt, drains, flow_direct);
    EXPECT_LE(report.iterations, 4);
    const double after = water(next, u);
    const double step_outflow = dt * (flow[kLeft] + flow[kRight]);
    EXPECT_NEAR(after - before, -step_outflow, 1e-14 * before);  // round-off of the sums
    outflow += step_outflow;
    v = next;
  }
  EXPECT_NEAR(water(v, u), w0 - outflow, 1e-14 * w0);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(u[i], u_direct[i], 1e-5) << i;
}

TEST(PressureSolver, RestoredFactorRepeatsTheIterationsBitForBit) {
  const int n = 100;
  PressureSolver a;
  a.set_links(chain(n, 3));
  Random rng(5);
  std::vector<double> v(n, 1e-7), u(n);
  for (double& x : u) x = rng.uniform(0.0, 1e5);
  std::array<double, kWallCount> flow{};
  const std::array<double, kWallCount> drains{1e4, 2e4, 0, 0};
  std::vector<double> next(v);
  for (double& x : next) x *= 1.0 + rng.uniform(-1e-4, 1e-4);
  a.step(v, next, v, next, u, kKw, 1e-7, drains, flow);
  PressureSolver b;
  b.set_links(chain(n, 3));
  b.restore_factor(a.factor_volumes(), a.factor_kw(), a.factor_dt());
  b.restore_increment(a.last_increment());  // the first guess of the next step
  std::vector<double> ua = u, ub = u;
  std::vector<double> later(next);
  for (double& x : later) x *= 1.0 + rng.uniform(-1e-4, 1e-4);
  const SolveReport ra = a.step(next, later, next, later, ua, kKw, 1e-7, drains, flow);
  const SolveReport rb = b.step(next, later, next, later, ub, kKw, 1e-7, drains, flow);
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_EQ(ua, ub);
}

// The solve itself, on a network shaped like a pore mesh (a grid with one diagonal per cell, so
// that the factor has long columns and a deep elimination tree, whose order the backward solve
// follows): after one exact step every pore's water balance of the header's equation holds to
// round-off of its terms (3.7e-12 of them at most), checked from the pipes without the
// solver's matrix.
TEST(PressureSolver, ExactStepSatisfiesEveryPoresBalanceOnAMeshLikeNetwork) {
  const int side = 24, n = side * side;
  Random rng(11);
  FlowLinks links;
  links.pores = static_cast<std::size_t>(n);
  auto link = [&](int a, int b) {
    links.pipe_pores.push_back({std::min(a, b), std::max(a, b)});
    links.pipe_conductance.push_back(rng.uniform(0.5e-9, 2e-9));
  };
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      const int k = i * side + j;
      if (j + 1 < side) link(k, k + 1);
      if (i + 1 < side) link(k, k + side);
      if (i + 1 < side && j + 1 < side) link(k, k + side + 1);
    }
  std::vector<double> v(n), next(n), u(n);
  for (int i = 0; i < n; ++i) {
    v[i] = rng.uniform(0.5e-10, 3e-10);
    next[i] = v[i] * (1.0 + rng.uniform(-1e-3, 1e-3));
    u[i] = rng.uniform(0.0, 2e5);
  }
  const double dt = 5e-7;  // dt C far above V / Kw, as in a sample of grains
  for (SolverKind kind : {SolverKind::kCholesky, SolverKind::kKeptFactor}) {
    PressureSolver solver(kind, 1e-9);
    solver.set_links(links);
    std::vector<double> after = u;
    std::array<double, kWallCount> flow{};
    solver.step(v, next, v, next, after, kKw, dt, kNoDrain, flow);
    std::vector<double> balance(n), scale(n);
    for (int i = 0; i < n; ++i) {
      balance[i] = next[i] * (1.0 + after[i] / kKw) - v[i] * (1.0 + u[i] / kKw);
      scale[i] = std::fabs(next[i] - v[i]) + next[i] * std::fabs(after[i] - u[i]) / kKw;
    }
    for (std::size_t k = 0; k < links.pipe_pores.size(); ++k) {
      const int a = links.pipe_pores[k][0], b = links.pipe_pores[k][1];
      const double flow_ab = dt * links.pipe_conductance[k] * (after[a] - after[b]);
      balance[a] += flow_ab;
      balance[b] -= flow_ab;
      scale[a] += std::fabs(flow_ab);
      scale[b] += std::fabs(flow_ab);
    }
    double worst = 0.0;
    for (int i = 0; i < n; ++i) worst = std::max(worst, std::fabs(balance[i]) / scale[i]);
    EXPECT_LT(worst, 1e-9) << (kind == SolverKind::kCholesky ? "Cholesky" : "kept factor");
  }
}

// Cavitation's active set with the kept factor (fluid/pressure_solver.hpp, Cavitation): a held
// set that differs from the factor's in a few pores is solved with the factor and a low-rank
// update instead of a new factorisation, and each step stays within the solver's tolerance of
// the exact (Cholesky) step from the same state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fluid/pressure_solver.hpp"
#include "util/random.hpp"

using namespace polydem;

namespace {

constexpr double kKw = 2.2e9;
const std::array<double, kWallCount> kNoDrain{};

// A pore mesh's shape (a grid with one diagonal per cell), pipes whose conductance over a step
// is of the order of the pores' storage V/Kw, so that the pressures differ from pore to pore.
FlowLinks mesh(int side, Random& rng) {
  FlowLinks links;
  links.pores = static_cast<std::size_t>(side * side);
  auto link = [&](int a, int b) {
    links.pipe_pores.push_back({std::min(a, b), std::max(a, b)});
    links.pipe_conductance.push_back(rng.uniform(0.5e-13, 2e-13));
  };
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      const int k = i * side + j;
      if (j + 1 < side) link(k, k + 1);
      if (i + 1 < side) link(k, k + side);
      if (i + 1 < side && j + 1 < side) link(k, k + side + 1);
    }
  return links;
}

}  // namespace

// 576 pores from 100 kPa, each pore's volume growing at its own rate with an oscillation of its
// own on top, so that pores cavitate (at PV = 2.3 kPa) and condense again, and the held set
// changes in a third of the steps (up to a fifth of the pores held). Every step of the kept
// factor (tolerance 10 Pa) is compared with the exact step from the same pressures and vapour:
// every pore's pressure within the tolerance, the vapour within twice the water that the
// tolerance stores in a pore, the water conserved by both; and the kept factor is renewed in
// fewer than a third of the steps whose held set changed (before the low-rank update, in every
// one of them and more: a new set within the step renewed it again). Measured: the held set
// changed in 102 steps (306 releases, at most 124 pores held), the factor renewed in 23, the
// largest difference 2.0 Pa.
TEST(PressureSolverCavitation, AChangingHeldSetKeepsTheFactorAndTheExactStepsPressures) {
  const int side = 24, n = side * side;
  const double tolerance = 10.0, pv = 2.3e3, dt = 5e-7;
  Random rng(17);
  const FlowLinks links = mesh(side, rng);
  std::vector<double> v0(n), drift(n), amplitude(n), phase(n);
  for (int i = 0; i < n; ++i) {
    v0[i] = rng.uniform(1e-10, 3e-10);
    drift[i] = rng.uniform(0.0, 0.3e-6);
    amplitude[i] = rng.uniform(0.0, 8e-5);
    phase[i] = rng.uniform(0.0, 6.283185307179586);
  }
  auto volume = [&](int step) {
    std::vector<double> v(n);
    for (int i = 0; i < n; ++i)
      v[i] = v0[i] * (1.0 + step * drift[i] +
                      amplitude[i] * std::sin(6.283185307179586 * step / 40.0 + phase[i]));
    return v;
  };
  PressureSolver kept(SolverKind::kKeptFactor, tolerance), exact(SolverKind::kCholesky);
  kept.set_links(links);
  exact.set_links(links);
  std::vector<double> u(n, 1e5), vapour(n, 0.0);
  int factorisations = 0, changed_steps = 0, most_held = 0, released = 0;
  double worst = 0.0, worst_vapour = 0.0;
  std::vector<double> v = volume(0);
  for (int step = 1; step <= 300; ++step) {
    const std::vector<double> next = volume(step);
    std::vector<double> u_exact = u, vapour_exact;
    std::vector<double> vapour_next;
    std::array<double, kWallCount> flow{};
    const Cavitation cav_exact{pv, &vapour, &vapour_exact};
    exact.step(v, next, v, next, u_exact, kKw, dt, kNoDrain, flow, &cav_exact);
    const Cavitation cav{pv, &vapour, &vapour_next};
    double before = 0.0, after = 0.0, after_exact = 0.0;
    for (int i = 0; i < n; ++i) before += v[i] - vapour[i] + v[i] * u[i] / kKw;
    const SolveReport report = kept.step(v, next, v, next, u, kKw, dt, kNoDrain, flow, &cav);
    int held = 0;
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      after += next[i] - vapour_next[i] + next[i] * u[i] / kKw;
      after_exact += next[i] - vapour_exact[i] + next[i] * u_exact[i] / kKw;
      worst = std::max(worst, std::fabs(u[i] - u_exact[i]));
      worst_vapour = std::max(
          worst_vapour, std::fabs(vapour_next[i] - vapour_exact[i]) / (next[i] * tolerance / kKw));
      held += vapour_next[i] > 0.0;
      changed = changed || ((vapour_next[i] > 0.0) != (vapour[i] > 0.0));
      released += vapour[i] > 0.0 && !(vapour_next[i] > 0.0);
    }
    EXPECT_NEAR(after, before, 1e-13 * before) << "step " << step;
    EXPECT_NEAR(after_exact, before, 1e-13 * before) << "step " << step;
    factorisations += report.factorised;
    changed_steps += changed;
    most_held = std::max(most_held, held);
    for (int i = 0; i < n; ++i) ASSERT_GE(u[i], pv - 1e-6) << "pore " << i << " step " << step;
    vapour = vapour_next;
    v = next;
  }
  std::printf(
      "300 steps: the held set changed in %d (at most %d of %d pores held, %d releases), the "
      "kept factor renewed in %d; largest difference from the exact step %.3g Pa, vapour %.3g "
      "of the tolerance's water\n",
      changed_steps, most_held, n, released, factorisations, worst, worst_vapour);
  EXPECT_GT(changed_steps, 80) << "the held set changes often";
  EXPECT_GT(released, 10) << "pores condense, too";
  EXPECT_GT(most_held, n / 10);
  EXPECT_LT(3 * factorisations, changed_steps);
  EXPECT_LE(worst, tolerance);
  EXPECT_LE(worst_vapour, 2.0);
}

// A restart keeps the factor (its storage volumes, Kw, dt and held set) and the last increment,
// not the update's columns: a solver restored from them recomputes the columns it needs from the
// same factor, so the continued steps are the same bits, with the update in use from the first
// of them.
TEST(PressureSolverCavitation, ARestoredSolverContinuesBitForBitWithTheHeldSetsUpdate) {
  const int side = 16, n = side * side;
  const double pv = 2.3e3, dt = 5e-7;
  Random rng(23);
  const FlowLinks links = mesh(side, rng);
  std::vector<double> v0(n), drift(n), amplitude(n), phase(n);
  for (int i = 0; i < n; ++i) {
    v0[i] = rng.uniform(1e-10, 3e-10);
    drift[i] = rng.uniform(0.0, 0.3e-6);
    amplitude[i] = rng.uniform(0.0, 8e-5);
    phase[i] = rng.uniform(0.0, 6.283185307179586);
  }
  auto volume = [&](int step) {
    std::vector<double> v(n);
    for (int i = 0; i < n; ++i)
      v[i] = v0[i] * (1.0 + step * drift[i] +
                      amplitude[i] * std::sin(6.283185307179586 * step / 40.0 + phase[i]));
    return v;
  };
  struct State {
    PressureSolver solver;
    std::vector<double> u, vapour;
  };
  auto advance = [&](State& s, int step) {
    const std::vector<double> v = volume(step - 1), next = volume(step);
    std::vector<double> vapour_next;
    std::array<double, kWallCount> flow{};
    const Cavitation cav{pv, &s.vapour, &vapour_next};
    const SolveReport report = s.solver.step(v, next, v, next, s.u, kKw, dt, kNoDrain, flow, &cav);
    s.vapour = vapour_next;
    return report;
  };
  State a{PressureSolver(SolverKind::kKeptFactor), std::vector<double>(n, 1e5),
          std::vector<double>(n, 0.0)};
  a.solver.set_links(links);
  int step = 1;
  // On to a step whose held set differs from its factor's (the update is in use).
  bool differs = false;
  for (; step <= 400 && !(differs && step > 60); ++step) {
    advance(a, step);
    int held_differ = 0;
    for (int i = 0; i < n; ++i)
      held_differ += (a.vapour[i] > 0.0) != (a.solver.factor_held()[i] != 0);
    differs = held_differ > 0;
  }
  ASSERT_TRUE(differs) << "the held set differs from the factor's at the restart";
  State b{PressureSolver(SolverKind::kKeptFactor), a.u, a.vapour};
  b.solver.set_links(links);
  b.solver.restore_factor(a.solver.factor_volumes(), a.solver.factor_kw(), a.solver.factor_dt());
  b.solver.restore_factor_held(a.solver.factor_held());
  b.solver.restore_increment(a.solver.last_increment());
  int kept_with_update = 0;
  for (int k = 0; k < 40; ++k, ++step) {
    const SolveReport ra = advance(a, step);
    const SolveReport rb = advance(b, step);
    ASSERT_EQ(a.u, b.u) << "step " << step;
    ASSERT_EQ(a.vapour, b.vapour) << "step " << step;
    EXPECT_EQ(ra.factorised, rb.factorised);
    kept_with_update += !ra.factorised;
  }
  EXPECT_GT(kept_with_update, 20);
}

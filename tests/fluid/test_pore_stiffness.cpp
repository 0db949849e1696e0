// The stiffness the water gives all the grains together through one implicit step
// (largest_water_frequency_squared, fluid/pore_stiffness.hpp; it bounds the cylinder method's time
// step), against a grain moving alone, on the 250-grain dense packing at the study's pipes. (A
// grain alone, and the per-pore estimate of it: test_pore_network.cpp.)
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "fluid/packing.hpp"
#include "fluid/pore_network.hpp"
#include "fluid/pore_stiffness.hpp"
#include "fluid/study_water.hpp"

using namespace polydem;

namespace {

// The drained time step of these grains at kn = 2e8 N/m (timestep auto 0.1).
constexpr double kStep = 5.55e-7;

std::vector<int> every_particle(const test::Scene& s) {
  std::vector<int> all(s.particles.size());
  for (std::size_t p = 0; p < all.size(); ++p) all[p] = static_cast<int>(p);
  return all;
}

double largest_own_frequency_squared(const PoreNetwork& net, const test::Scene& s, double dt) {
  const std::vector<ParticleStiffness> k = exact_added_stiffness(net, dt, every_particle(s));
  double largest = 0.0;
  for (std::size_t p = 0; p < k.size(); ++p)
    largest = std::max({largest, k[p].largest_translation() / s.particles.mass[p],
                        k[p].angle / s.particles.inertia[p]});
  return largest;
}

}  // namespace

// All the grains together: the power iteration gives the largest eigenvalue of
// B = M^-1/2 G^T A^-1 G M^-1/2 over (x, y, theta) of every grain, here formed column by column
// from sparse solves and decomposed densely (an independent construction of the same matrix).
TEST(PoreStiffness, TheWaterFrequencyIsTheLargestEigenvalueOfTheCoupledGrains) {
  const test::Scene s = test::dense_packing();
  for (double kw : {2.2e9, 2.2e12}) {
    PoreNetwork net(test::study_water(kw));
    net.start(s.particles, s.shapes, s.walls);
    const FlowLinks& links = net.links();
    const int n = static_cast<int>(links.pores);
    std::vector<Eigen::Triplet<double>> entries;
    for (int i = 0; i < n; ++i) entries.emplace_back(i, i, net.storage()[i] / kw);
    for (std::size_t k = 0; k < links.pipe_pores.size(); ++k) {
      const int a = links.pipe_pores[k][0], b = links.pipe_pores[k][1];
      const double c = kStep * links.pipe_conductance[k];
      entries.insert(entries.end(), {{a, a, c}, {b, b, c}, {a, b, -c}, {b, a, -c}});
    }
    ASSERT_TRUE(links.drain_pore.empty());
    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(a);
    ASSERT_EQ(ldlt.info(), Eigen::Success);
    // G M^-1/2, dense: pores x (3 per grain).
    const int dofs = 3 * static_cast<int>(s.particles.size());
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, dofs);
    const VolumeGradient& grad = net.gradient();
    for (int i = 0; i < n; ++i)
      for (int k = grad.row_begin[i]; k < grad.row_begin[i + 1]; ++k) {
        const int p = grad.particle[k];
        const double m = s.particles.mass[p], inertia = s.particles.inertia[p];
        g(i, 3 * p) += grad.d_position[k].x / std::sqrt(m);
        g(i, 3 * p + 1) += grad.d_position[k].y / std::sqrt(m);
        g(i, 3 * p + 2) += grad.d_angle[k] / std::sqrt(inertia);
      }
    const Eigen::MatrixXd solved = ldlt.solve(g);
    const Eigen::MatrixXd b = g.transpose() * solved;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 * (b + b.transpose()),
                                                               Eigen::EigenvaluesOnly);
    const double dense = eigen.eigenvalues().maxCoeff();
    const double power =
        largest_water_frequency_squared(net, kStep, s.particles.mass, s.particles.inertia);
    const double own = largest_own_frequency_squared(net, s, kStep);
    std::printf(
        "Kw %g: largest eigenvalue %.6g (dense), %.6g (power iteration); a grain's own "
        "largest %.6g\n",
        kw, dense, power, own);
    EXPECT_NEAR(power, dense, 1e-3 * dense) << "Kw " << kw;
    EXPECT_LE(power, dense * (1 + 1e-9)) << "a Rayleigh quotient cannot pass the largest";
    EXPECT_GE(power, own * (1 - 1e-9)) << "the largest eigenvalue is at least every diagonal";
  }
}

// Stiffer water: a grain moving alone pushes its water into the neighbouring pores within the
// step, so its stiffness grows slowly with Kw; when the grains move together the water has less
// room, and the largest frequency of all the grains is above the grain alone's at every Kw (1.5
// times it at the study's Kw 2.2e9): this is why the time step follows the coupled grains
// (water_step_bound, sim/pore_pressure.hpp). With every wetted outline closed (a grain the walls
// cut no longer pumps water as it moves into a wall, fluid/pore_geometry.hpp) both saturate:
// 1.75e12, 2.60e12, 3.04e12, 3.16e12 1/s^2 at Kw 2.2e9 to 2.2e12. With the open outlines of
// before 2026-12-25 the coupled frequency kept growing, to 8 times the grain alone's at 2.2e12,
// the pumping of the wall-cut grains.
TEST(PoreStiffness, CollectiveWaterStiffnessExceedsAGrainsOwnAndSaturatesWithKw) {
  const test::Scene s = test::dense_packing();
  const double kw[] = {2.2e9, 2.2e10, 2.2e11, 2.2e12};
  double ratio[4], collective[4];
  for (int k = 0; k < 4; ++k) {
    PoreNetwork net(test::study_water(kw[k]));
    net.start(s.particles, s.shapes, s.walls);
    const double own = largest_own_frequency_squared(net, s, kStep);
    collective[k] =
        largest_water_frequency_squared(net, kStep, s.particles.mass, s.particles.inertia);
    ratio[k] = collective[k] / own;
    std::printf(
        "Kw %g: largest w^2 of a grain alone %.4g, of all grains %.4g (1/s^2), ratio %.3g\n", kw[k],
        own, collective[k], ratio[k]);
    EXPECT_GT(ratio[k], 1.2) << "Kw " << kw[k];
    if (k > 0) EXPECT_GT(collective[k], collective[k - 1]) << "Kw " << kw[k];
  }
  EXPECT_LT(collective[3] / collective[2], 1.1) << "saturated: Kw x 10 adds less than 10%";
  EXPECT_LT(collective[3] / collective[0], 3.0) << "Kw x 1000";
}

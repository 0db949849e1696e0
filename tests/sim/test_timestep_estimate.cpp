// The multi-contact critical step (Simulation::multi_contact_timestep, manual/physics.md, Time
// step): 2 / sqrt(lambda) for a Gershgorin bound lambda on the largest eigenvalue of
// M^-1/2 K M^-1/2. Exact for one head-on contact; on a cloud of overlapping grains an upper
// bound on the eigenvalue of the assembled stiffness, and not far above it.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "scene.hpp"

using namespace polydem;
using namespace polydem::test;

TEST(TimestepEstimate, OneHeadOnContactGivesTheTwoBodyFrequencyExactly) {
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  sim.add_shape(square_shape("sq", 2e-3));
  sim.add_material({"grain", 2650, 2e8, 0.0, 0.0});  // no shear stiffness: the normal mode alone
  sim.add_particle(0, 0, {0.0, 0.0}, 0.0);
  sim.add_particle(0, 0, {2e-3 - 1e-6, 0.0}, 0.0);
  sim.setup_forces();
  ASSERT_EQ(sim.contacts().touching_count(), 1u);
  // The relative mode: lambda = k (1/m + 1/m).
  const double m = sim.particles().mass[0];
  EXPECT_NEAR(sim.multi_contact_timestep(), 2.0 / std::sqrt(2.0 * 2e8 / m), 1e-12 * 1e-5);
}

TEST(TimestepEstimate, GershgorinBoundsTheLargestEigenvalueOfTheAssembledContactStiffness) {
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  overlapping_cloud(sim, 60, 0.012, 4);
  sim.set_max_depth_ratio_allowed(1e300);  // a random cloud overlaps deeply on purpose
  sim.setup_forces();
  const Particles& p = sim.particles();
  const ContactList& c = sim.contacts();
  ASSERT_GT(c.touching_count(), 20u);
  // K = sum over contacts and directions d of k g g^T, g = (d, (x_c - x_i) x d) on i and the
  // negative (with x_j) on j; scaled by M^-1/2.
  const int n = static_cast<int>(3 * p.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  const Material m = sim.materials()[0];
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.touching[k]) continue;
    const int i = c.pairs[k].i, j = c.pairs[k].j;
    for (const auto& [stiffness, d] : {std::pair{m.kn, c.normal[k]}, {m.ks, perp(c.normal[k])}}) {
      Eigen::VectorXd h = Eigen::VectorXd::Zero(n);
      for (const auto& [body, sign] : {std::pair{i, 1.0}, {j, -1.0}}) {
        h(3 * body) = sign * d.x / std::sqrt(p.mass[body]);
        h(3 * body + 1) = sign * d.y / std::sqrt(p.mass[body]);
        h(3 * body + 2) =
            sign * cross(c.point[k] - p.position[body], d) / std::sqrt(p.inertia[body]);
      }
      a += stiffness * h * h.transpose();
    }
  }
  const double largest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues().maxCoeff();
  const double exact_step = 2.0 / std::sqrt(largest);
  const double bound_step = sim.multi_contact_timestep();
  std::printf("  %zu contacts: exact %.4g s, Gershgorin %.4g s, single-contact %.4g s\n",
              c.touching_count(), exact_step, bound_step, sim.critical_timestep());
  EXPECT_LE(bound_step, exact_step * (1.0 + 1e-12));
  EXPECT_GT(bound_step, 0.3 * exact_step);
}

// The stress-force-fabric relation of Rothenburg & Bathurst (analysis/fabric.hpp,
// manual/physics.md, Fabric) on a dense 300-polygon drained shear at 200 kPa: the Love-Weber
// q/p (p = (s1 + s3)/2, q = s1 - s3) against the model's 2 (a_c + a_n + a_t) / (2 + a_c a_n) of
// the contacts within 10% at 2, 5 and 10% axial strain, each the mean of the rows within 0.5%
// strain of it (measured 2026-12-25: 0.982, 0.999, 1.012), and against the first-order sum
// a_c + a_n + a_t within 20% (1.082, 1.147, 1.137: the product term a_c a_n / 2 is 0.10 to 0.15
// here). Suite FabricValidation: label `validation` (18 s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "analysis/fabric.hpp"
#include "analysis/soil.hpp"
#include "test_laboratory_scene.hpp"

using namespace polydem;
using namespace polydem::test;

TEST(FabricValidation, DenseDrainedShearStressRatioFollowsTheForceAndFabricAnisotropies) {
  LabSample lab;
  Simulation& sim = lab.sim;
  make_study_sample(sim, 300, 7);
  ASSERT_TRUE(consolidate(sim, 200e3, 0.0));  // dense: no friction while consolidating
  struct Row {
    double ea, q_over_p, sum, ac, an, at;
  };
  std::vector<Row> rows;
  long steps = 0;
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    if (++steps % 250 != 0) return;
    const PrincipalStresses ps = principal_stresses(love_weber_stress(s));
    const Fabric f = contact_fabric(s);
    rows.push_back({lab_strains(s).axial, (ps.s1 - ps.s3) / (0.5 * (ps.s1 + ps.s3)),
                    f.ac + f.an + f.at, f.ac, f.an, f.at});
  }));
  ShearOptions options;
  options.rate = 2.0;
  options.strain = 0.105;
  options.drainage = Drainage::Drained;
  options.sigma3 = 200e3;
  shear(sim, options);
  for (double strain : {0.02, 0.05, 0.10}) {
    Row mean{};
    int n = 0;
    for (const Row& r : rows) {
      if (std::abs(r.ea - strain) > 0.005) continue;
      mean.q_over_p += r.q_over_p;
      mean.sum += r.sum;
      mean.ac += r.ac;
      mean.an += r.an;
      mean.at += r.at;
      ++n;
    }
    ASSERT_GT(n, 0) << strain;
    const double k = 1.0 / n;
    const double q_over_p = mean.q_over_p * k, sum = mean.sum * k;
    const double ac = mean.ac * k, an = mean.an * k, at = mean.at * k;
    const double model = 2.0 * sum / (2.0 + ac * an);
    std::printf(
        "ea %.2f: q/p %.4f, 2 (ac + an + at) / (2 + ac an) %.4f (ratio %.4f), "
        "ac + an + at %.4f (ratio %.4f; ac %.4f an %.4f at %.4f), %d rows\n",
        strain, q_over_p, model, model / q_over_p, sum, sum / q_over_p, ac, an, at, n);
    EXPECT_NEAR(model / q_over_p, 1.0, 0.10) << "at axial strain " << strain;
    EXPECT_NEAR(sum / q_over_p, 1.0, 0.20) << "at axial strain " << strain;
  }
}

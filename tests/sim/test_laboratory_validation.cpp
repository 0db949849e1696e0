// Short physics checks of the biaxial laboratory (manual/physics.md, Qualitative checks), 150
// polygons, 10% axial strain. Suite LabValidation: filter with `ctest -E LabValidation` (or
// --gtest_filter=-LabValidation.*) to keep a quick run quick.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "analysis/soil.hpp"
#include "test_laboratory_scene.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

// How the sample is consolidated before the shear (150 polygons placed at 40% solid fraction,
// seed 7; void ratios at 200 kPa measured when the tests were written):
//   Dense: friction 0 during consolidation (e = 0.207).
//   Deck:  the material friction 0.5 throughout, as the study's in.loose_drained (e = 0.317).
//          Not loose at this size: the sample contracts by 0.8% to ea = 2% and then
//          dilates (ev = -0.02 at 10%; u = -2.6 kPa at 6% in constant volume).
//   Loose: friction 1.0 during consolidation (e = 0.362), then the material friction 0.5 at the
//          same pressure (consolidate_loose; e = 0.332). The friction 1.0 is a test device to get
//          a loose state with 150 particles, not the study's value.
enum class Prep { Dense, Deck, Loose };

struct Curve {
  double e0 = 0.0;  // void ratio at the start of the shear
  std::vector<double> ea, ev, q, u, inertial;
};

Curve shear_curve(double pressure, Prep prep, Drainage drainage, double strain = 0.10,
                  unsigned long long seed = 7) {
  LabSample lab;
  Simulation& sim = lab.sim;
  make_study_sample(sim, 150, seed);
  switch (prep) {
    case Prep::Dense:
      EXPECT_TRUE(consolidate(sim, pressure, 0.0));
      break;
    case Prep::Deck:
      EXPECT_TRUE(consolidate(sim, pressure));
      break;
    case Prep::Loose:
      EXPECT_TRUE(consolidate_loose(sim, pressure, 1.0));
      break;
  }
  ShearOptions options;
  options.rate = 2.0;  // I ~ 4e-4 at 200 kPa
  options.strain = strain;
  options.drainage = drainage;
  options.sigma3 = pressure;
  Curve c;
  c.e0 = void_ratio(sim);
  long steps = 0;
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    if (++steps % 500 != 0) return;
    const LabStrains e = lab_strains(s);
    const PrincipalStresses ps = principal_stresses(love_weber_stress(s));
    c.ea.push_back(e.axial);
    c.ev.push_back(e.volumetric);
    c.q.push_back(ps.s1 - ps.s3);
    c.u.push_back(excess_pore_pressure(s));
    c.inertial.push_back(inertial_number(s));
  }));
  shear(sim, options);
  return c;
}

double mean_tail(const std::vector<double>& v, double fraction = 0.2) {
  const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(v.size() * fraction));
  double s = 0.0;
  for (std::size_t k = v.size() - n; k < v.size(); ++k) s += v[k];
  return s / static_cast<double>(n);
}

// Value of `v` at the first sample with axial strain >= ea (the last sample if none).
double at_strain(const Curve& c, const std::vector<double>& v, double ea) {
  for (std::size_t k = 0; k < c.ea.size(); ++k)
    if (c.ea[k] >= ea) return v[k];
  return v.back();
}

// Largest drop of v below its running maximum (a dilation phase shows up here for ev).
double max_drawdown(const std::vector<double>& v) {
  double peak = v.empty() ? 0.0 : v.front();
  double drop = 0.0;
  for (double x : v) {
    peak = std::max(peak, x);
    drop = std::max(drop, peak - x);
  }
  return drop;
}

}  // namespace

TEST(LabValidation, DenseSampleContractsThenDilatesWithPeakDeviator) {
  const Curve c = shear_curve(200e3, Prep::Dense, Drainage::Drained);
  ASSERT_FALSE(c.ev.empty());
  const double max_contraction = *std::max_element(c.ev.begin(), c.ev.end());
  EXPECT_GT(max_contraction, 0.0) << "initial contraction";
  EXPECT_LT(c.ev.back(), max_contraction - 0.005) << "then dilation";
  EXPECT_LT(c.ev.back(), 0.0) << "net dilation";
  const double peak = *std::max_element(c.q.begin(), c.q.end());
  EXPECT_GT(peak, 1.05 * mean_tail(c.q)) << "peak above the late deviator";
}

// Loose preparation (see Prep::Loose). Measured: e0 = 0.332 (dense 0.207); ev = +0.009, +0.017,
// +0.027, +0.036 at ea = 1, 2, 5, 10% (mean of the last 20%: 0.0355); largest dip of ev below its
// running maximum 0.0035 (stick-slip of 150 grains), against 0.05 for the dense sample;
// q = 63, 89, 116, 354 kPa; I < 5e-4. Other seeds (1-4) also contract by 0.017-0.037 at 10%,
// but one (seed 4) dilates by 0.012 after 5%: with 150 grains the late curve depends on the
// seed; 300 grains (seed 7, e0 = 0.314) did no better and take 19 s.
// On the mean curve of three samples (seeds 7, 8, 9): 150 grains are few, and one sample's
// volumetric strain has stick-slip collapses and recoveries of up to 1% whose timing changes
// with the last bits of the arithmetic (the storage order of the particles, say); the mean of
// three keeps the claim (contraction throughout) and not the noise of one trajectory.
TEST(LabValidation, LooseSampleContracts) {
  Curve c;
  const unsigned long long seeds[] = {7, 8, 9};
  for (unsigned long long seed : seeds) {
    const Curve one = shear_curve(200e3, Prep::Loose, Drainage::Drained, 0.10, seed);
    ASSERT_FALSE(one.ev.empty());
    EXPECT_GT(one.e0, 0.30) << "a loose sample (the dense one is at e = 0.21), seed " << seed;
    if (c.ev.empty()) {
      c = one;
      for (double& v : c.ev) v /= 3.0;
      continue;
    }
    const std::size_t n = std::min(c.ev.size(), one.ev.size());
    c.ev.resize(n);
    c.ea.resize(n);
    c.inertial.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      c.ev[k] += one.ev[k] / 3.0;
      c.inertial[k] = std::max(c.inertial[k], one.inertial[k]);
    }
  }
  // Measured (2026-12-15): max drawdown 0.0033, tail 0.025, ev(2%) = 0.016; with the storage
  // sorted every 250, 500 or 3000 steps instead of 1000: drawdown 0.0009 to 0.0033.
  EXPECT_GT(at_strain(c, c.ev, 0.02), 0.005) << "contraction from the start";
  EXPECT_GT(mean_tail(c.ev), 0.02) << "net contraction at 8-10%";
  EXPECT_GT(mean_tail(c.ev), at_strain(c, c.ev, 0.02)) << "still contracting after 2%";
  EXPECT_LT(max_drawdown(c.ev), 0.006) << "no dilation phase beyond stick-slip noise";
  EXPECT_LT(*std::max_element(c.inertial.begin(), c.inertial.end()), 1e-3) << "quasi-static";
}

TEST(LabValidation, DeviatorGrowsWithConfiningPressure) {
  const Curve low = shear_curve(200e3, Prep::Deck, Drainage::Drained, 0.06);
  const Curve high = shear_curve(800e3, Prep::Deck, Drainage::Drained, 0.06);
  EXPECT_GT(mean_tail(high.q), 1.3 * mean_tail(low.q));
}

// Loose preparation (see Prep::Loose), constant volume. Measured: u = 71, 158, 199 kPa at
// ea = 0.5, 1, 2%, then u stays at about 199 kPa = s3'(start) to 6%: p' and q fall to a few kPa,
// the static liquefaction of a very loose sample. (Once p' is near 0 the inertial number is no
// longer small; only the build-up of u is checked.)
TEST(LabValidation, ConstantVolumeLooseSampleBuildsPositivePorePressure) {
  const double pc = 200e3;
  const Curve c = shear_curve(pc, Prep::Loose, Drainage::ConstantVolume, 0.06);
  ASSERT_FALSE(c.u.empty());
  const double u05 = at_strain(c, c.u, 0.005);
  const double u1 = at_strain(c, c.u, 0.01);
  const double u2 = at_strain(c, c.u, 0.02);
  EXPECT_GT(u05, 0.05 * pc) << "positive from the start";
  EXPECT_GT(u1, u05) << "growing";
  EXPECT_GT(u2, u1) << "growing";
  for (std::size_t k = 0; k < c.u.size(); ++k)
    if (c.ea[k] >= 0.005) EXPECT_GT(c.u[k], 0.0) << "at ea = " << c.ea[k];
  EXPECT_GT(mean_tail(c.u), 0.5 * pc) << "large: most of the effective stress is lost";
  EXPECT_LE(mean_tail(c.u), 1.01 * pc) << "u cannot exceed s3'(start)";
  EXPECT_LT(c.inertial.front(), 1e-3) << "quasi-static at the start";
}

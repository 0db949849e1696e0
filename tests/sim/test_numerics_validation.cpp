// Results that do not move with numerical choices (issue: stresses a geotechnical engineer can
// trust): the peak and large-strain stress ratio q/p and the void ratio of a drained shear
// change by less than 3% when the damping mode changes (local 0.3, local 0.7, viscous 0.3) and
// when the shear rate is halved. A long run (ctest label `validation`); the figures are printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "analysis/soil.hpp"
#include "test_laboratory_scene.hpp"
#include "util/error.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

constexpr double kSigma3 = 200e3;
constexpr double kStrain = 0.20;
constexpr double kLargeStrainFrom = 0.15;  // the large-strain window: 15% to 20% axial strain

struct ShearFigures {
  double peak_ratio = 0.0;   // max q/p
  double large_ratio = 0.0;  // mean q/p over the large-strain window
  double large_e = 0.0;      // mean void ratio over it
};

const Simulation& dense_sample() {
  static LabSample* lab = [] {
    auto* made = new LabSample;
    make_study_sample(made->sim, 300, 7);
    if (!consolidate(made->sim, kSigma3, 0.0)) throw Error("the test sample did not consolidate");
    return made;
  }();
  return lab->sim;
}

ShearFigures drained_figures(const ContactSettings& contact, double rate) {
  LabSample lab;
  Simulation& sim = lab.sim;
  copy_state(dense_sample(), sim);
  sim.contact = contact;
  ShearFigures f;
  double ratio_sum = 0.0, e_sum = 0.0;
  long window = 0, steps = 0;
  // Rows every 0.1% of axial strain, whatever the rate.
  const long every = std::max(1L, std::lround(0.001 / (rate * sim.timestep())));
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    if (++steps % every) return;
    const Stress2 st = love_weber_stress(s);
    const double ratio = deviator_stress(st) / mean_stress(st);
    f.peak_ratio = std::max(f.peak_ratio, ratio);
    if (lab_strains(s).axial >= kLargeStrainFrom) {
      ratio_sum += ratio;
      e_sum += void_ratio(s);
      ++window;
    }
  }));
  ShearOptions options;
  options.rate = rate;
  options.strain = kStrain;
  options.sigma3 = kSigma3;
  shear(sim, options);
  f.large_ratio = ratio_sum / static_cast<double>(window);
  f.large_e = e_sum / static_cast<double>(window);
  return f;
}

ContactSettings damping(Damping mode, double value) {
  ContactSettings c;
  c.damping = mode;
  (mode == Damping::Local ? c.local_alpha : c.viscous_zeta) = value;
  return c;
}

void expect_close(const ShearFigures& f, const ShearFigures& ref, const std::string& what) {
  std::printf("%-22s peak q/p %.4f (%+.2f%%)  large-strain q/p %.4f (%+.2f%%)  e %.4f (%+.2f%%)\n",
              what.c_str(), f.peak_ratio, 100 * (f.peak_ratio / ref.peak_ratio - 1),
              f.large_ratio, 100 * (f.large_ratio / ref.large_ratio - 1), f.large_e,
              100 * (f.large_e / ref.large_e - 1));
  EXPECT_NEAR(f.peak_ratio / ref.peak_ratio, 1.0, 0.03) << what;
  EXPECT_NEAR(f.large_ratio / ref.large_ratio, 1.0, 0.03) << what;
  EXPECT_NEAR(f.large_e / ref.large_e, 1.0, 0.03) << what;
}

}  // namespace

TEST(NumericsValidation, DrainedResultsMoveLessThanThreePercentWithDampingAndRate) {
  const ShearFigures ref = drained_figures(damping(Damping::Local, 0.7), 1.0);
  std::printf("%-22s peak q/p %.4f  large-strain q/p %.4f  e %.4f\n", "local 0.7, rate 1/s",
              ref.peak_ratio, ref.large_ratio, ref.large_e);
  expect_close(drained_figures(damping(Damping::Local, 0.3), 1.0), ref, "local 0.3");
  expect_close(drained_figures(damping(Damping::Viscous, 0.3), 1.0), ref, "viscous 0.3");
  expect_close(drained_figures(damping(Damping::Local, 0.7), 0.5), ref, "local 0.7, rate 0.5/s");
}

// Results that do not move with numerical choices, for the shears the study runs: on the contact
// dashpots (`contact linear damping viscous 0.3`, the study's decision, manual/validation.md).
// The large-strain (20% to 40%) stress ratio q/p and void ratio, and the peak q/p, of a dense
// drained shear at 200 kPa must not move by more than 3% when the shear rate is halved (0.5/s
// against 1/s) or the time step is halved (`timestep auto 0.05` against 0.1). After the peak a
// sample of 300 grains flows by stick-slip, and the trajectories of two numerical variants part:
// their large-strain values differ by several % from one sample to the next, whatever the mean
// difference, so one sample cannot tell 3%. Seven samples (seeds 7 to 13) are sheared, and each
// figure's mean difference from the reference (viscous 0.3 at 1/s, auto 0.1) must lie, with its
// 95% interval (Student t, 6 degrees of freedom), within 3%. The dashpots' ratio is physics, not
// numerics: viscous 0.5 is sheared as well and its difference printed, not bounded. A long run
// (ctest label `validation`); the figures are printed.
// History: the earlier form of this test took local damping 0.7 as its reference and failed,
// because local damping moves with the rate (a sample still dilating at 40%, its large-strain e
// 10.2% +- 4.8 above the dashpots'); the dashpots do not (manual/commands/contact.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "analysis/soil.hpp"
#include "test_laboratory_scene.hpp"
#include "util/error.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

constexpr double kSigma3 = 200e3;
constexpr double kStrain = 0.40;
constexpr double kLargeStrainFrom = 0.20;  // the large-strain window: 20% to 40% axial strain

struct ShearFigures {
  double peak_ratio = 0.0;   // max q/p
  double large_ratio = 0.0;  // mean q/p over the large-strain window
  double large_e = 0.0;      // mean void ratio over it
};

const Simulation& dense_sample(unsigned long long seed) {
  static std::map<unsigned long long, LabSample*> samples;
  LabSample*& lab = samples[seed];
  if (!lab) {
    lab = new LabSample;
    make_study_sample(lab->sim, 300, seed);
    if (!consolidate(lab->sim, kSigma3, 0.0)) throw Error("the test sample did not consolidate");
  }
  return lab->sim;
}

ShearFigures drained_figures(unsigned long long seed, const ContactSettings& contact, double rate,
                             double step_safety) {
  LabSample lab;
  Simulation& sim = lab.sim;
  copy_state(dense_sample(seed), sim);
  sim.set_contact(contact);
  sim.set_timestep_auto(step_safety);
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

struct Variant {
  std::string name;
  ContactSettings contact;
  double rate;
  double step_safety;
  bool bounded;  // numerics (bounded by 3%) or physics (printed only)
};

double relative(double value, double reference) { return value / reference - 1.0; }

}  // namespace

TEST(NumericsValidation, DashpotShearsDoNotMoveWithRateAndTimeStep) {
  const ContactSettings dashpots = damping(Damping::Viscous, 0.3);
  const std::vector<Variant> variants = {
      {"rate 0.5/s", dashpots, 0.5, 0.1, true},
      {"auto 0.05", dashpots, 1.0, 0.05, true},
      {"viscous 0.5", damping(Damping::Viscous, 0.5), 1.0, 0.1, false}};
  const std::vector<unsigned long long> seeds = {7, 8, 9, 10, 11, 12, 13};
  constexpr double kT95 = 2.447;  // Student t, 97.5%, 6 degrees of freedom
  ASSERT_EQ(seeds.size(), 7u);
  // Relative differences from the reference, per variant and figure, one per seed.
  const char* figures[] = {"peak q/p", "large-strain q/p", "large-strain e"};
  std::vector<std::array<std::vector<double>, 3>> differences(variants.size());
  for (unsigned long long seed : seeds) {
    const ShearFigures ref = drained_figures(seed, dashpots, 1.0, 0.1);
    std::printf("seed %llu, viscous 0.3, 1/s, auto 0.1: peak q/p %.4f  large-strain q/p %.4f  "
                "e %.4f\n",
                seed, ref.peak_ratio, ref.large_ratio, ref.large_e);
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const ShearFigures f =
          drained_figures(seed, variants[v].contact, variants[v].rate, variants[v].step_safety);
      const double d[3] = {relative(f.peak_ratio, ref.peak_ratio),
                           relative(f.large_ratio, ref.large_ratio),
                           relative(f.large_e, ref.large_e)};
      std::printf("seed %llu, %-12s peak q/p %+.2f%%  large-strain q/p %+.2f%%  e %+.2f%%\n", seed,
                  variants[v].name.c_str(), 100 * d[0], 100 * d[1], 100 * d[2]);
      for (int k = 0; k < 3; ++k) differences[v][k].push_back(d[k]);
    }
  }
  for (std::size_t v = 0; v < variants.size(); ++v)
    for (int k = 0; k < 3; ++k) {
      const std::vector<double>& x = differences[v][k];
      const double n = static_cast<double>(x.size());
      double mean = 0.0, square = 0.0;
      for (double d : x) mean += d / n;
      for (double d : x) square += (d - mean) * (d - mean);
      const double sd = std::sqrt(square / (n - 1.0));
      const double half = kT95 * sd / std::sqrt(n);
      std::printf("%-12s %-17s mean %+.2f%% +- %.2f%% (95%%), sd %.2f%%%s\n",
                  variants[v].name.c_str(), figures[k], 100 * mean, 100 * half, 100 * sd,
                  variants[v].bounded ? "" : " (physics: reported, not bounded)");
      if (variants[v].bounded) {
        EXPECT_LT(std::fabs(mean) + half, 0.03) << variants[v].name << ", " << figures[k];
      }
    }
}

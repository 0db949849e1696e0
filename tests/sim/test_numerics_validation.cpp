// Results that do not move with numerical choices: the peak and large-strain stress ratio q/p
// and the void ratio of a dense drained shear at 200 kPa, when the damping mode changes (local
// 0.3, local 0.7, viscous 0.3) and when the shear rate is halved. After the peak a sample of 300
// grains flows by stick-slip, and the trajectories of two numerical variants part: their
// large-strain values differ by 4% to 12% (standard deviation) from one sample to the next,
// whatever the mean difference. One sample cannot tell 3%; so seven samples (seeds 7 to 13) are
// sheared, and each figure's mean difference from the reference (local 0.7 at 1/s) must lie,
// with its 95% interval (Student t, 6 degrees of freedom), within 3%. A long run (ctest label
// `validation`, 17 minutes on one core on 2026-12-16); the figures are printed. It fails: viscous
// 0.3 (normal and tangential dashpots) lowers the large-strain q/p by 6.7% +- 5.4 (2026-12-17),
// and experiments on one degree of freedom place the gap in the local damping of the grains'
// translation; it closes as the shear slows: local 0.7 at 0.25/s is 4.8% +- 4.8 below its 1/s
// value, 2% above the dashpots', which do not move when the rate is halved
// (manual/commands/contact.md: thirteen variants on these samples, and six 1000-grain samples,
// where the gap at 1/s is 2.5% +- 3.8); the half rate's large-strain q/p (-3.0% +- 6.6) and
// local 0.3's (-0.3% +- 3.3) are within 3% only as means; local 0.3 leaves the large-strain e
// 4.0% +- 3.0 lower. Sheared on to 40%, the e of local damping keeps rising while the dashpots'
// stays (viscous against local 0.7: -10.2% +- 4.8 at 30-40%; manual/validation.md, "Beyond
// 20%"): no damping design tried brings the two within 3%.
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
constexpr double kStrain = 0.20;
constexpr double kLargeStrainFrom = 0.12;  // the large-strain window: 12% to 20% axial strain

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

ShearFigures drained_figures(unsigned long long seed, const ContactSettings& contact, double rate) {
  LabSample lab;
  Simulation& sim = lab.sim;
  copy_state(dense_sample(seed), sim);
  sim.set_contact(contact);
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
};

double relative(double value, double reference) { return value / reference - 1.0; }

}  // namespace

TEST(NumericsValidation, DrainedResultsDoNotMoveWithDampingAndRate) {
  const std::vector<Variant> variants = {{"local 0.3", damping(Damping::Local, 0.3), 1.0},
                                         {"viscous 0.3", damping(Damping::Viscous, 0.3), 1.0},
                                         {"rate 0.5/s", damping(Damping::Local, 0.7), 0.5}};
  const std::vector<unsigned long long> seeds = {7, 8, 9, 10, 11, 12, 13};
  constexpr double kT95 = 2.447;  // Student t, 97.5%, 6 degrees of freedom
  ASSERT_EQ(seeds.size(), 7u);
  // Relative differences from the reference, per variant and figure, one per seed.
  const char* figures[] = {"peak q/p", "large-strain q/p", "large-strain e"};
  std::vector<std::array<std::vector<double>, 3>> differences(variants.size());
  for (unsigned long long seed : seeds) {
    const ShearFigures ref = drained_figures(seed, damping(Damping::Local, 0.7), 1.0);
    std::printf("seed %llu, local 0.7, 1/s: peak q/p %.4f  large-strain q/p %.4f  e %.4f\n", seed,
                ref.peak_ratio, ref.large_ratio, ref.large_e);
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const ShearFigures f = drained_figures(seed, variants[v].contact, variants[v].rate);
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
      std::printf("%-12s %-17s mean %+.2f%% +- %.2f%% (95%%), sd %.2f%%\n",
                  variants[v].name.c_str(), figures[k], 100 * mean, 100 * half, 100 * sd);
      EXPECT_LT(std::fabs(mean) + half, 0.03) << variants[v].name << ", " << figures[k];
    }
}

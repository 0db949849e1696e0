// Results that do not move with numerical choices: the peak and large-strain stress ratio q/p
// and the void ratio of a dense drained shear at 200 kPa, when the damping mode changes (local
// 0.3, local 0.7, viscous 0.3) and when the shear rate is halved, on three samples of 300 grains
// (seeds 7, 8, 9). The peak is a sharp quantity: each variant within 3% of the reference on
// each sample. After the peak a sample this small flows by stick-slip, and its large-strain
// values scatter by about 6% from one sample to the next (measured on 400 grains: q/p 0.93,
// 1.02, 0.90 for three seeds), and by as much from one numerical variant to the next on the
// same sample, as the trajectories part: a difference of 3% is not resolvable from one sample,
// so the means over the three samples are compared, within 5%. A long run (ctest label
// `validation`, 8 to 17 minutes on one core); the figures are printed. Run on 2026-12-16 it
// fails on the viscous variant: large-strain q/p -7.2% (lower on every seed) with the lateral
// servo on the whole wall stress, -13.6% (-11.8, -20.9, -8.1) with the servo on the springs'
// part that holds sigma3 more tightly (manual/commands/contact.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <map>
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

ShearFigures drained_figures(unsigned long long seed, const ContactSettings& contact,
                             double rate) {
  LabSample lab;
  Simulation& sim = lab.sim;
  copy_state(dense_sample(seed), sim);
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
  const unsigned long long seeds[] = {7, 8, 9};
  std::vector<double> large_ratio(variants.size(), 0.0), large_e(variants.size(), 0.0);
  for (unsigned long long seed : seeds) {
    const ShearFigures ref = drained_figures(seed, damping(Damping::Local, 0.7), 1.0);
    std::printf("seed %llu, local 0.7, 1/s: peak q/p %.4f  large-strain q/p %.4f  e %.4f\n",
                seed, ref.peak_ratio, ref.large_ratio, ref.large_e);
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const ShearFigures f = drained_figures(seed, variants[v].contact, variants[v].rate);
      std::printf("seed %llu, %-12s peak q/p %+.2f%%  large-strain q/p %+.2f%%  e %+.2f%%\n", seed,
                  variants[v].name.c_str(), 100 * relative(f.peak_ratio, ref.peak_ratio),
                  100 * relative(f.large_ratio, ref.large_ratio),
                  100 * relative(f.large_e, ref.large_e));
      EXPECT_NEAR(relative(f.peak_ratio, ref.peak_ratio), 0.0, 0.03)
          << "seed " << seed << ", " << variants[v].name;
      large_ratio[v] += relative(f.large_ratio, ref.large_ratio) / 3.0;
      large_e[v] += relative(f.large_e, ref.large_e) / 3.0;
    }
  }
  for (std::size_t v = 0; v < variants.size(); ++v) {
    std::printf("mean of 3 samples, %-12s large-strain q/p %+.2f%%  e %+.2f%%\n",
                variants[v].name.c_str(), 100 * large_ratio[v], 100 * large_e[v]);
    EXPECT_NEAR(large_ratio[v], 0.0, 0.05) << variants[v].name;
    EXPECT_NEAR(large_e[v], 0.0, 0.05) << variants[v].name;
  }
}

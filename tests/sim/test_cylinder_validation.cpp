// The reference study's verification of the cylinder method, restated where it holds
// (manual/validation.md, "The cylinder method against constant volume"): with pipes that keep the
// pores' pressures even (a small flow pressure, manual/commands/undrained.md "The drainage
// number"), the cylinder method's excess pore pressure u and deviator q at 4% axial strain
// approach those of the constant-volume method as the water's bulk modulus rises from 2.2e7 to
// 2.2e8 to 2.2e9 Pa, on a loose and on a dense sample of 300 grains at 200 kPa: within 5% at
// 2.2e9, the gap strictly shrinking for the dense sample's u; elsewhere the cylinder's value
// moves past constant volume's between 2.2e8 and 2.2e9 by up to 1.7% of p'0, so the gap at the
// stiffer waters is a fraction of 2.2e7's without shrinking strictly (the tests say which). The
// study's literal pipes (450 um at 1/s, a flow pressure of several times p') are run beside them
// and their gaps printed (the manual reports them): there the pores are far from even and the
// verification does not hold.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "analysis/soil.hpp"
#include "sim/pore_pressure.hpp"
#include "test_laboratory_scene.hpp"
#include "util/error.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

constexpr double kPressure = 200e3;
constexpr double kStrain = 0.04;
constexpr double kEarly = 0.01;            // the loose sample liquefies between 1% and 4%
constexpr double kEvenDiameter = 3600e-6;  // 4096 times the conductance of the study's pipes
constexpr double kStudyDiameter = 450e-6;

struct Reading {
  double u = 0.0, q = 0.0, p = 0.0, spread = 0.0;
};
struct Shear {
  Reading early, end;  // at 1% and at 4%
  double uflow = 0.0;  // Kw R t_eq at the start, over p'0
};

Reading read(const Simulation& sim) {
  Reading r;
  r.u = excess_pore_pressure(sim);
  const Stress2 s = love_weber_stress(sim);
  r.q = deviator_stress(s);
  r.p = mean_stress(s);
  if (sim.find_force<PorePressure>()) r.spread = pore_pressure_spread(sim);
  return r;
}

Shear undrained_to(const Simulation& sample, Drainage drainage, double kw, double diameter) {
  LabSample lab;
  Simulation& sim = lab.sim;
  copy_state(sample, sim);
  sim.lab().cylinder.kw = kw;
  sim.lab().cylinder.diameter = diameter;
  sim.lab().cylinder.u0 = 10e3;
  ShearOptions options;
  options.rate = 1.0;
  options.strain = kStrain;
  options.drainage = drainage;
  prepare_shear(sim, options);
  Shear result;
  if (drainage == Drainage::Cylinder)
    result.uflow = kw * options.rate * equalisation_time(sim) / kPressure;
  bool early = false;
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    if (early || lab_strains(s).axial < kEarly) return;
    early = true;
    result.early = read(s);
  }));
  shear(sim, options);
  result.end = read(sim);
  return result;
}

struct Gaps {
  double u[3], q[3];  // |cylinder - constant volume| / p'0, at Kw 2.2e7, 2.2e8, 2.2e9
};

// Shears `sample` by constant volume and by the cylinder method at the three Kw with even pores
// and with the study's pipes; returns the gaps at 1% and at 4% (even pores), printing all.
void compare(const Simulation& sample, const char* name, Gaps& early, Gaps& end, Gaps& study_end) {
  const Shear cv = undrained_to(sample, Drainage::ConstantVolume, 0.0, 0.0);
  const double kws[3] = {2.2e7, 2.2e8, 2.2e9};
  for (int k = 0; k < 3; ++k) {
    const Shear even = undrained_to(sample, Drainage::Cylinder, kws[k], kEvenDiameter);
    const Shear study = undrained_to(sample, Drainage::Cylinder, kws[k], kStudyDiameter);
    early.u[k] = std::fabs(even.early.u - cv.early.u) / kPressure;
    early.q[k] = std::fabs(even.early.q - cv.early.q) / kPressure;
    end.u[k] = std::fabs(even.end.u - cv.end.u) / kPressure;
    end.q[k] = std::fabs(even.end.q - cv.end.q) / kPressure;
    study_end.u[k] = std::fabs(study.end.u - cv.end.u) / kPressure;
    study_end.q[k] = std::fabs(study.end.q - cv.end.q) / kPressure;
    const struct {
      const char* at;
      const Reading &c, &e, &s;
    } rows[2] = {{"1%", cv.early, even.early, study.early}, {"4%", cv.end, even.end, study.end}};
    for (const auto& r : rows)
      std::printf(
          "%s, Kw %.1e, at %s (kPa): constant volume u %.1f q %.1f p' %.1f; %.0f um (uflow %.3g "
          "p'0): u %.1f q %.1f p' %.1f uspread %.2f; %.0f um (uflow %.3g p'0): u %.1f q %.1f p' "
          "%.1f uspread %.2f\n",
          name, kws[k], r.at, r.c.u / 1e3, r.c.q / 1e3, r.c.p / 1e3, kEvenDiameter * 1e6,
          even.uflow, r.e.u / 1e3, r.e.q / 1e3, r.e.p / 1e3, r.e.spread / 1e3, kStudyDiameter * 1e6,
          study.uflow, r.s.u / 1e3, r.s.q / 1e3, r.s.p / 1e3, r.s.spread / 1e3);
  }
}

}  // namespace

// Dense (dilates; u -248 kPa by constant volume at 4%, q 1250 kPa): u's gap shrinks strictly,
// 8.8%, 2.1%, 0.9% of |u_cv| (4.4, 1.0, 0.5% of p'0); q's is 3.8%, 0.25% and 1.0% of q_cv:
// within 1% of it from 2.2e8 on, where it is as close as one shear's q is to another's (its
// value rises with Kw, 1203, 1247, 1263 kPa, past constant volume's), so q is held within 5%
// and closer at 2.2e9 than at 2.2e7, not strictly. At the study's pipes u's gap is 12.3%, 6.0%
// and 5.4% (2026-12-25).
TEST(CylinderValidation, StiffWaterApproachesConstantVolumeOnADenseSampleWithEvenPores) {
  LabSample lab;
  make_study_sample(lab.sim, 300, 5);
  ASSERT_TRUE(consolidate(lab.sim, kPressure, 0.0));
  Gaps early{}, end{}, study{};
  compare(lab.sim, "dense", early, end, study);
  EXPECT_LT(end.u[1], end.u[0]);
  EXPECT_LT(end.u[2], end.u[1]);
  EXPECT_LT(end.u[2], 0.05 * 247.9e3 / kPressure) << "within 5% of u_cv";
  EXPECT_LT(end.q[2], end.q[0]);
  EXPECT_LT(end.q[2], 0.05 * 1250e3 / kPressure) << "within 5% of q_cv";
  EXPECT_GT(study.u[2], 2.0 * end.u[2]) << "the study's pipes do not keep the pores even";
}

// Loose (contracts, and liquefies by constant volume between 1% and 4%: u 197 kPa, p' 6.8 kPa at
// 4%). Before it liquefies (1%) the cylinder method's u, q and p' move with Kw towards constant
// volume's and past it: u 92.3, 115.2, 118.1 kPa against 114.7 (gaps 11.2%, 0.26%, 1.7% of p'0),
// q 57.9, 50.4, 49.6 against 50.5; so the gap at 2.2e8 and 2.2e9 is a fraction of 2.2e7's and
// within 5% at 2.2e9, but not strictly shrinking past 2.2e8. At 4% both methods have liquefied
// at every Kw with even pores, u within 0.7% of p'0 of constant volume's at all three (the gap
// is set by what is left of p', not by Kw) and q a few kPa by both. At the study's pipes the
// cylinder sample has not liquefied at 4% (p' 32 to 55 kPa): u 9.3% to 17.4% of |u_cv| below.
TEST(CylinderValidation, StiffWaterApproachesConstantVolumeOnALooseSampleWithEvenPores) {
  LabSample lab;
  make_study_sample(lab.sim, 300, 5);
  ASSERT_TRUE(consolidate_loose(lab.sim, kPressure));
  Gaps early{}, end{}, study{};
  compare(lab.sim, "loose", early, end, study);
  for (int k = 1; k < 3; ++k) {
    EXPECT_LT(early.u[k], 0.5 * early.u[0]) << "Kw index " << k;
    EXPECT_LT(early.q[k], 0.5 * early.q[0]) << "Kw index " << k;
  }
  EXPECT_LT(early.u[2], 0.05 * 114.7e3 / kPressure) << "within 5% of u_cv at 1%";
  EXPECT_LT(early.q[2], 0.05 * 50.5e3 / kPressure) << "within 5% of q_cv at 1%";
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(end.u[k], 0.01) << "liquefied by both, Kw index " << k;
    EXPECT_LT(end.q[k], 0.05) << "Kw index " << k;
  }
  EXPECT_GT(study.u[2], 5.0 * end.u[2]) << "the study's pipes do not keep the pores even";
}

// The stress paths of the laboratory (sim/stress_path.hpp): one control law, K0 and anisotropic
// consolidation, the constant-p' and extension shears on study samples of 150-200 grains.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "boundary/walls.hpp"
#include "sim/stress_path.hpp"
#include "test_laboratory_scene.hpp"
#include "util/error.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

double axis_stress(const Simulation& s, int axis) {
  return pair_stress(s.boundary(), axis, s.thickness());
}

// K0 or ratio consolidation of `from` to `pressure`; true when converged.
bool consolidate_path(Simulation& sim, double pressure, ConsolidationPath path, double ratio = 1.0,
                      long max_steps = 400000) {
  ConsolidationOptions options;
  options.pressure = pressure;
  options.path = path;
  options.ratio = ratio;
  ConsolidationStage stage(options, unbalanced_force_ratio);
  sim.run(max_steps, &stage);
  sim.boundary().stop();
  return stage.converged();
}

// 150 study grains consolidated frictionless at 200 kPa (the decks' dense sample, small).
const Simulation& dense_150() {
  static LabSample* lab = nullptr;
  if (!lab) {
    lab = new LabSample;
    make_study_sample(lab->sim, 150, 7);
    if (!consolidate(lab->sim, 200e3, 0.0)) throw Error("the test sample did not consolidate");
  }
  return lab->sim;
}

}  // namespace

TEST(StressPathLaw, CoupledTargetsFollowTheOtherAxis) {
  EXPECT_EQ(axis_target(AxisControl::stress(2e5), 123.0), 2e5);
  EXPECT_EQ(axis_target(AxisControl::coupled(Coupling::ConstantMean, 2e5), 3e5), 1e5);
  EXPECT_EQ(axis_target(AxisControl::coupled(Coupling::Ratio, 0.5), 3e5), 1.5e5);
  EXPECT_EQ(axis_target(AxisControl::coupled(Coupling::Offset, 5e4), 1e5), 1.5e5);
  // Both faces move: the extent changes at rate * length.
  EXPECT_EQ(strain_rate_speed(2.0, 0.1), -0.1);
  EXPECT_EQ(strain_rate_speed(-2.0, 0.1), 0.1);
}

TEST(StressPathLaw, StrainRateDriveMovesTheExtentAtTheRateAndHeldFacesStay) {
  Walls w;
  w.active = true;
  w.position = {0.0, 0.02, 0.0, 0.04};
  ServoSettings servo;
  servo.kn = 1e8;
  servo.dt = 1e-6;
  servo.max_speed = 1.0;
  drive_axis(w, kPairY, AxisControl::strain_rate(1.0, 0.04), servo);
  drive_axis(w, kPairX, AxisControl::held(), servo);
  const double dt = 1e-3;
  EXPECT_NEAR(w.extent_after(kPairY, dt), 0.04 - 1.0 * 0.04 * dt, 1e-15);
  EXPECT_EQ(w.extent_after(kPairX, dt), 0.02);
  // The constant-area rule: W' H' = W H after the step.
  const double speed = constant_area_speed(w, w.area(), dt);
  set_pair_outward_speed(w, kPairX, speed);
  EXPECT_NEAR(w.extent_after(kPairX, dt) * w.extent_after(kPairY, dt), 0.02 * 0.04, 1e-18);
}

// `consolidate P k0`: the lateral walls never move, so the lateral strain is zero on every step
// (asserted to 1e-6 and seen exactly 0), while the axial stress rises from the isotropic 200 kPa
// of the sample to P = 400 kPa and the lateral one is what the sample gives, K0 = s3/s1 below 1.
TEST(StressPathConsolidation, K0KeepsTheLateralStrainZeroWhileTheAxialStressReachesP) {
  LabSample lab;
  Simulation& sim = lab.sim;
  copy_state(dense_150(), sim);
  const double width0 = sim.boundary().width();
  const double height0 = sim.boundary().height();
  double worst = 0.0;
  long steps = 0;
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    worst = std::max(worst, std::fabs(s.boundary().width() - width0) / width0);
    ++steps;
  }));
  ASSERT_TRUE(consolidate_path(sim, 400e3, ConsolidationPath::K0));
  EXPECT_GT(steps, 1000);
  EXPECT_LT(worst, 1e-6);
  EXPECT_EQ(worst, 0.0) << "the walls are held still";
  EXPECT_NEAR(axis_stress(sim, kPairY) / 400e3, 1.0, 0.01);
  const double k0 = ConsolidationStage::stress_ratio(sim);
  EXPECT_GT(k0, 0.1);
  EXPECT_LT(k0, 1.0);
  EXPECT_LT(sim.boundary().height(), height0) << "compressed along y only";
  RecordProperty("K0", std::to_string(k0));
  std::printf(
      "K0 loading from isotropic 200 kPa to 400 kPa (150 grains, friction 0.5): K0 = %.4f, axial "
      "strain "
      "%.5f\n",
      k0, (height0 - sim.boundary().height()) / height0);
}

// `consolidate P ratio K`: at convergence s3/s1 is K within the tolerance and the axial stress P.
TEST(StressPathConsolidation, RatioHoldsS3OverS1AtKWithinTheTolerance) {
  LabSample lab;
  Simulation& sim = lab.sim;
  copy_state(dense_150(), sim);
  ASSERT_TRUE(consolidate_path(sim, 400e3, ConsolidationPath::Ratio, 0.5));
  EXPECT_NEAR(ConsolidationStage::stress_ratio(sim) / 0.5, 1.0, 0.01);
  EXPECT_NEAR(axis_stress(sim, kPairY) / 400e3, 1.0, 0.01);
}

TEST(StressPathConsolidation, RatioOutsideZeroToOneIsRefused) {
  for (double k : {0.0, -0.5, 1.5, std::nan("")}) {
    ConsolidationOptions options;
    options.pressure = 1e5;
    options.path = ConsolidationPath::Ratio;
    options.ratio = k;
    EXPECT_THROW(ConsolidationStage(options, unbalanced_force_ratio), Error) << k;
  }
}

// `shear ... path constant_p`, drained: the lateral target 2 p0 - s_axial keeps the walls' mean
// stress (wxx + wyy)/2 within 1% of its start value on every 1000th step (the rows of a deck's
// `thermo 1000`, 0.055% of strain apart) after the first 0.1% of axial strain, while q grows to
// its peak. Between them slip events of this small sample (the axial stress down by 6% in 200
// steps) leave the lateral servo behind by more: within 2% on every 100th step (1.31% seen here,
// 1.15% on the example deck's sample, rms 0.3%; the drained servo's own bound is 2% too).
TEST(StressPathShear, ConstantPHoldsTheMeanWallStressWithinOnePercent) {
  LabSample lab;
  Simulation& sim = lab.sim;
  copy_state(dense_150(), sim);
  sim.modify_contact([](ContactSettings& c) {
    c.damping = Damping::Viscous;  // the decks' shear damping
    c.viscous_zeta = 0.3;
  });
  const double p0 = 0.5 * (axis_stress(sim, kPairX) + axis_stress(sim, kPairY));
  double worst = 0.0, worst_between = 0.0, q_max = 0.0;
  long rows = 0;
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    if (s.step() % 100 != 0 || shear_axial_strain(s) < 0.001) return;
    const double p = 0.5 * (axis_stress(s, kPairX) + axis_stress(s, kPairY));
    worst_between = std::max(worst_between, std::fabs(p / p0 - 1.0));
    q_max = std::max(q_max, axis_stress(s, kPairY) - axis_stress(s, kPairX));
    if (s.step() % 1000 != 0) return;
    worst = std::max(worst, std::fabs(p / p0 - 1.0));
    ++rows;
  }));
  ShearOptions options;
  options.rate = 1.0;
  options.strain = 0.03;
  options.path = ShearPath::ConstantMean;
  shear(sim, options);
  EXPECT_GT(rows, 40);
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(worst_between, 0.02);
  EXPECT_NEAR(sim.lab().mean_stress0, p0, 1e-4 * p0);
  EXPECT_GT(q_max, 0.5 * p0) << "the sample was sheared";
  std::printf(
      "constant p' (150 grains, 200 kPa, 3%%): largest |p/p0 - 1| %.5f over %ld rows every 1000 "
      "steps, %.5f every 100 steps, q max %.0f Pa\n",
      worst, rows, worst_between, q_max);
}

namespace {
// The mean q/p of the particles (Love-Weber) between strains from and to (magnitudes), of a
// drained shear of dense_150() along `path` to `to` at sigma3 200 kPa, viscous 0.3.
struct LargeStrain {
  double stress_ratio = 0.0;   // mean q/p
  double axial = 0.0;          // ea at the end
  double lateral_error = 0.0;  // largest |wxx / sigma3 - 1| after 0.1%
  long rows = 0;
};
LargeStrain large_strain_ratio(ShearPath path, double from, double to) {
  LabSample lab;
  Simulation& sim = lab.sim;
  copy_state(dense_150(), sim);
  sim.modify_contact([](ContactSettings& c) {
    c.damping = Damping::Viscous;
    c.viscous_zeta = 0.3;
  });
  LargeStrain out;
  double sum = 0.0;
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    if (s.step() % 100 != 0) return;
    const double e = std::fabs(shear_axial_strain(s));
    if (e > 0.001)
      out.lateral_error =
          std::max(out.lateral_error, std::fabs(axis_stress(s, kPairX) / 200e3 - 1.0));
    if (e < from) return;
    sum += deviator_stress(love_weber_stress(s)) / particle_mean_stress(s);
    ++out.rows;
  }));
  ShearOptions options;
  options.rate = 1.0;
  options.strain = to;
  options.sigma3 = 200e3;
  options.path = path;
  shear(sim, options);
  out.axial = shear_axial_strain(sim);
  out.stress_ratio = out.rows > 0 ? sum / out.rows : 0.0;
  return out;
}
}  // namespace

// Extension: the axial walls move apart (ea < 0 grows in magnitude to -S) at a constant lateral
// stress, and q = s1 - s3 (the lateral stress now the major one) reaches a large-strain q/p that
// in 2D, with no intermediate principal stress, is the compression's. One 150-grain sample gives
// one realisation of each: the mean over 6-10% still fluctuates by some 10% between samples
// (the study's 1000-grain ensembles: q/p at 10% 1.10 with members 5-10% apart), so the bound
// here is 25%; the ensemble comparison is a validation run.
TEST(StressPathShear, ExtensionReachesTheLargeStrainStressRatioOfCompression) {
  const LargeStrain compression = large_strain_ratio(ShearPath::Compression, 0.06, 0.10);
  const LargeStrain extension = large_strain_ratio(ShearPath::Extension, 0.06, 0.10);
  EXPECT_GE(compression.axial, 0.10);
  EXPECT_LE(extension.axial, -0.10);
  EXPECT_GT(extension.axial, -0.10 - 1e-3);
  EXPECT_LT(extension.lateral_error, 0.02) << "the lateral stress held in extension too";
  ASSERT_GT(compression.rows, 50);
  ASSERT_GT(extension.rows, 50);
  EXPECT_GT(extension.stress_ratio, 0.3) << "sheared, with the lateral stress the major one";
  EXPECT_NEAR(extension.stress_ratio / compression.stress_ratio, 1.0, 0.25);
  std::printf(
      "q/p at 6-10%%, 150 grains, 200 kPa: compression %.4f (%ld rows), extension %.4f "
      "(%ld rows), ratio %.4f; lateral error in extension %.4f\n",
      compression.stress_ratio, compression.rows, extension.stress_ratio, extension.rows,
      extension.stress_ratio / compression.stress_ratio, extension.lateral_error);
}

// Laboratory stages (sim/laboratory.hpp): consolidation by servo walls, drained and
// constant-volume shear, against closed forms and the tolerances.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "analysis/soil.hpp"
#include "boundary/servo.hpp"
#include "test_laboratory_scene.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

double wall_stress(const Simulation& sim, int pair) {
  return pair_stress(sim.walls, pair, sim.thickness);
}

}  // namespace

// PHYSICS.md 5.6 for the depth law: a column of n equal squares (side a, frictionless) pressed
// face to face by the four walls at P. Vertically the n - 1 particle contacts and the 2 wall
// contacts are springs in series, each carrying P a t, so H shrinks by (n + 1) P a t / kn;
// laterally each square touches both walls with P a t: W shrinks by 2 P a t / kn. (A 2D
// lattice of squares also overlaps at the diagonal corners, which under the depth law carry
// kn delta / sqrt 2 and stiffen the interior: not the closed form's assumption.)
TEST(LaboratoryConsolidation, SquareColumnShortensAsSeriesSpringsUnderDepthLaw) {
  LabSample lab;
  Simulation& sim = lab.sim;
  const double a = 2e-3, kn = 1e8, pressure = 1e6;
  const int n = 4;
  sim.add_shape(square_shape("sq", a));
  sim.add_material({"m", 2650, kn, 5e7, 0.0});
  sim.contact.damping = Damping::Local;
  sim.contact.local_alpha = 0.7;
  for (int j = 0; j < n; ++j) sim.add_particle(0, 0, {0.5 * a, (j + 0.5) * a}, 0.0);
  sim.walls.active = true;
  sim.walls.position = {0.0, a, 0.0, n * a};
  sim.set_timestep_auto(0.1);
  ConsolidationOptions options;
  options.pressure = pressure;
  options.tolerance = 1e-4;
  options.ufr_limit = 1e-4;
  ConsolidationStage stage(options, unbalanced_force_ratio);
  sim.run(200000, &stage);
  ASSERT_TRUE(stage.converged()) << stage.report(sim);
  // Each contact carries P times its share of the current wall length: W t vertically, H t / n
  // laterally (the lengths shrink by about 1% here, which the check resolves).
  const double delta_vertical = pressure * sim.walls.width() * sim.thickness / kn;
  const double delta_lateral = pressure * sim.walls.height() / n * sim.thickness / kn;
  EXPECT_NEAR((n * a - sim.walls.height()) / ((n + 1) * delta_vertical), 1.0, 0.01);
  EXPECT_NEAR((a - sim.walls.width()) / (2 * delta_lateral), 1.0, 0.01);
  // Against the nominal delta = P a t / kn of PHYSICS.md 5.6: within the 1-2% length change.
  const double delta = pressure * a * sim.thickness / kn;
  EXPECT_NEAR((n * a - sim.walls.height()) / ((n + 1) * delta), 1.0, 0.03);
  // Love-Weber: equal to the walls up to the overlap depth / side (1% here).
  const Stress2 lw = love_weber_stress(sim);
  EXPECT_NEAR(lw.xx / pressure, 1.0, 0.015);
  EXPECT_NEAR(lw.yy / pressure, 1.0, 0.015);
}

class LaboratoryConsolidationAt : public ::testing::TestWithParam<double> {};

TEST_P(LaboratoryConsolidationAt, ReachesPressureWithinToleranceOnBothPairs) {
  LabSample lab;
  Simulation& sim = lab.sim;
  make_study_sample(sim, 150, 7);
  const double p = GetParam();
  ASSERT_TRUE(consolidate(sim, p, 0.0));
  EXPECT_NEAR(wall_stress(sim, kPairX) / p, 1.0, 0.01);
  EXPECT_NEAR(wall_stress(sim, kPairY) / p, 1.0, 0.01);
  EXPECT_LT(unbalanced_force_ratio(sim), 0.01);
  EXPECT_EQ(sim.contact.friction_override, -1.0);
  // Quasi-static: the Love-Weber average agrees with the walls.
  const Stress2 lw = love_weber_stress(sim);
  EXPECT_NEAR(lw.xx / wall_stress(sim, kPairX), 1.0, 0.03);
  EXPECT_NEAR(lw.yy / wall_stress(sim, kPairY), 1.0, 0.03);
  // The shear part is a fluctuation of a 150-grain sample (walls frictionless): a few percent.
  EXPECT_LT(std::fabs(lw.xy) / p, 0.05);
}

INSTANTIATE_TEST_SUITE_P(StudyPressures, LaboratoryConsolidationAt,
                         ::testing::Values(200e3, 1600e3),
                         [](const auto& info) { return info.param < 1e6 ? "kPa200" : "kPa1600"; });

TEST(LaboratoryConsolidation, StopsUnconvergedAtMaxStepsAndReportsStresses) {
  LabSample lab;
  Simulation& sim = lab.sim;
  make_study_sample(sim, 60, 3);
  ConsolidationOptions options;
  options.pressure = 200e3;
  ConsolidationStage stage(options, unbalanced_force_ratio);
  sim.run(500, &stage);
  EXPECT_FALSE(stage.converged());
  EXPECT_NE(stage.report(sim).find("target 200000 Pa"), std::string::npos) << stage.report(sim);
}

TEST(LaboratoryConsolidation, ServoWallNeverMovesFasterThanTheCap) {
  LabSample lab;
  Simulation& sim = lab.sim;
  make_study_sample(sim, 60, 3);
  ConsolidationOptions options;
  options.pressure = 200e3;
  options.max_speed = 0.05;
  ConsolidationStage stage(options, unbalanced_force_ratio);
  double fastest = 0.0;
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    for (double v : s.walls.velocity) fastest = std::max(fastest, std::fabs(v));
  }));
  sim.run(3000, &stage);
  EXPECT_GT(fastest, 0.0);
  EXPECT_LE(fastest, 0.05);
  EXPECT_NEAR(fastest, 0.05, 1e-12) << "an empty box must approach at the cap";
}

// The progress (and so the ETA) follows what the stage waits for: the stress, the unbalanced
// force ratio and the hold. It used to be the stress fraction alone, which read 98% or more
// through the whole hold and the settling before it.
TEST(LaboratoryConsolidation, ProgressFollowsTheHoldAndReachesOneOnlyWhenConverged) {
  LabSample lab;
  Simulation& sim = lab.sim;
  make_study_sample(sim, 100, 3, 0.0);
  ConsolidationOptions options;
  options.pressure = 200e3;
  options.hold_steps = 2000;
  ConsolidationStage stage(options, unbalanced_force_ratio);
  long steps = 0, near_done = 0, holding = 0;
  double before_hold = 0.0, last = 0.0;
  bool converged_at_one = false;
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    ++steps;
    const double p = stage.progress(s);
    EXPECT_GE(p, 0.0);
    EXPECT_LE(p, 1.0);
    if (stage.converged()) {
      converged_at_one = p == 1.0;
      return;
    }
    EXPECT_LT(p, 1.0) << "step " << s.step;
    if (stage.holding())
      ++holding;
    else
      before_hold = std::max(before_hold, p);
    if (p >= 0.98) ++near_done;
    last = p;
  }));
  sim.run(400000, &stage);
  ASSERT_TRUE(stage.converged());
  EXPECT_TRUE(converged_at_one);
  EXPECT_GE(holding, options.hold_steps);
  EXPECT_LE(before_hold, 0.8 + 1e-12) << "the hold's share is still to come";
  EXPECT_GT(last, 0.95) << "the last step of the hold is nearly done";
  // At 98% or more only in the last tenth of each hold.
  EXPECT_LE(near_done, (stage.restarts() + 1) * (options.hold_steps / 10 + 1));
}

TEST(LaboratoryShear, DrainedKeepsSigma3WithinTwoPercentAndStopsAtTheStrain) {
  LabSample lab;
  Simulation& sim = lab.sim;
  make_study_sample(sim, 150, 7);
  ASSERT_TRUE(consolidate(sim, 200e3, 0.0));
  ShearOptions options;
  options.rate = 1.0;  // the decks' rate
  options.strain = 0.02;
  options.sigma3 = 200e3;
  double worst = 0.0;
  long steps = 0;
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    if (++steps % 50 == 0) worst = std::max(worst, std::fabs(wall_stress(s, kPairX) / 200e3 - 1.0));
  }));
  shear(sim, options);
  EXPECT_LT(worst, 0.02);
  const LabStrains e = lab_strains(sim);
  EXPECT_GE(e.axial, 0.02);
  EXPECT_LT(e.axial, 0.02 + 2.0 * options.rate * sim.timestep());
  EXPECT_FALSE(sim.lab.shearing);
  for (double v : sim.walls.velocity) EXPECT_EQ(v, 0.0);
}

TEST(LaboratoryShear, ConstantVolumeKeepsAreaWithinOneInAMillion) {
  LabSample lab;
  Simulation& sim = lab.sim;
  make_study_sample(sim, 150, 7);
  ASSERT_TRUE(consolidate(sim, 200e3, 0.0));
  ShearOptions options;
  options.rate = 2.0;
  options.strain = 0.02;
  options.drainage = Drainage::ConstantVolume;
  const double area0 = sim.walls.area();
  const double centre_x = sim.walls.position[kLeft] + sim.walls.position[kRight];
  double worst = 0.0;
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    worst = std::max(worst, std::fabs(s.walls.area() / area0 - 1.0));
  }));
  shear(sim, options);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GE(lab_strains(sim).axial, 0.02);
  EXPECT_NEAR(lab_strains(sim).volumetric, 0.0, 1e-6);
  // The sample stays centred.
  EXPECT_NEAR(sim.walls.position[kLeft] + sim.walls.position[kRight], centre_x, 1e-12);
}

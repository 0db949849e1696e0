// Laboratory stages (sim/laboratory.hpp): consolidation by servo walls, drained and
// constant-volume shear, against closed forms and the tolerances.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "analysis/soil.hpp"
#include "boundary/servo.hpp"
#include "test_laboratory_scene.hpp"
#include "util/error.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

double wall_stress(const Simulation& sim, int pair) {
  return pair_stress(sim.walls(), pair, sim.thickness());
}

}  // namespace

// manual/physics.md (Closed-form checks, the column of squares) for the depth law: a column of n
// equal squares (side a, frictionless) pressed face to face by the four walls at P. Vertically the
// n - 1 particle contacts and the 2 wall contacts are springs in series, each carrying P a t, so H
// shrinks by (n + 1) P a t / kn; laterally each square touches both walls with P a t: W shrinks by
// 2 P a t / kn. (A 2D lattice of squares also overlaps at the diagonal corners, which under the
// depth law carry kn delta / sqrt 2 and stiffen the interior: not the closed form's assumption.)
TEST(LaboratoryConsolidation, SquareColumnShortensAsSeriesSpringsUnderDepthLaw) {
  LabSample lab;
  Simulation& sim = lab.sim;
  const double a = 2e-3, kn = 1e8, pressure = 1e6;
  const int n = 4;
  sim.add_shape(square_shape("sq", a));
  sim.add_material({"m", 2650, kn, 5e7, 0.0});
  sim.modify_contact([&](ContactSettings& c) {
    c.damping = Damping::Local;
    c.local_alpha = 0.7;
  });
  for (int j = 0; j < n; ++j) sim.add_particle(0, 0, {0.5 * a, (j + 0.5) * a}, 0.0);
  sim.modify_walls([&](Walls& w) {
    w.active = true;
    w.position = {0.0, a, 0.0, n * a};
  });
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
  const double delta_vertical = pressure * sim.walls().width() * sim.thickness() / kn;
  const double delta_lateral = pressure * sim.walls().height() / n * sim.thickness() / kn;
  EXPECT_NEAR((n * a - sim.walls().height()) / ((n + 1) * delta_vertical), 1.0, 0.01);
  EXPECT_NEAR((a - sim.walls().width()) / (2 * delta_lateral), 1.0, 0.01);
  // Against the nominal delta = P a t / kn of manual/physics.md (Closed-form checks, the column of
  // squares): within the 1-2% length change.
  const double delta = pressure * a * sim.thickness() / kn;
  EXPECT_NEAR((n * a - sim.walls().height()) / ((n + 1) * delta), 1.0, 0.03);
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
  EXPECT_EQ(sim.contact().friction_override, -1.0);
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
    for (double v : s.walls().velocity) fastest = std::max(fastest, std::fabs(v));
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
    EXPECT_LT(p, 1.0) << "step " << s.step();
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
  EXPECT_FALSE(sim.lab().shearing);
  for (double v : sim.walls().velocity) EXPECT_EQ(v, 0.0);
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
  const double area0 = sim.walls().area();
  const double centre_x = sim.walls().position[kLeft] + sim.walls().position[kRight];
  double worst = 0.0;
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    worst = std::max(worst, std::fabs(s.walls().area() / area0 - 1.0));
  }));
  shear(sim, options);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GE(lab_strains(sim).axial, 0.02);
  EXPECT_NEAR(lab_strains(sim).volumetric, 0.0, 1e-6);
  // The sample stays centred.
  EXPECT_NEAR(sim.walls().position[kLeft] + sim.walls().position[kRight], centre_x, 1e-12);
}

namespace {

const Simulation& dense_150() {
  static LabSample* lab = nullptr;
  if (!lab) {
    lab = new LabSample;
    make_study_sample(lab->sim, 150, 7);
    if (!consolidate(lab->sim, 200e3, 0.0)) throw Error("the test sample did not consolidate");
  }
  return lab->sim;
}

struct CappedShear {
  std::vector<double> inertial;  // inertial_number after every step
  std::vector<double> rate;      // the axial rate in force after every step
  std::vector<long> step;
  std::vector<Vec2> positions;  // at the end
  double time = 0.0;            // simulated time of the shear
};

// A constant-volume shear of dense_150() at R = 1/s to `strain`, with inertial cap `cap` (0: none).
CappedShear capped_shear(double cap, double strain) {
  LabSample lab;
  Simulation& sim = lab.sim;
  copy_state(dense_150(), sim);
  CappedShear out;
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    out.inertial.push_back(inertial_number(s));
    out.rate.push_back(s.lab().axial_rate);
    out.step.push_back(s.step());
  }));
  ShearOptions options;
  options.rate = 1.0;
  options.strain = strain;
  options.drainage = Drainage::ConstantVolume;
  options.max_inertial = cap;
  const double start = sim.time();
  shear(sim, options);
  EXPECT_GE(lab_strains(sim).axial, strain);
  out.time = sim.time() - start;
  out.positions = sim.particles().position;
  return out;
}

}  // namespace

// `shear ... inertial I` caps the axial rate at I sqrt(p' / rho) / d, set every
// kInertialCheckEvery steps from the particles' mean stress: where it binds, the inertial number
// is I at every check and stays near it in between; where it does not, the shear is the uncapped
// one bit for bit.
TEST(LaboratoryShear, InertialCapHoldsTheInertialNumberAndLeavesAShearBelowItAlone) {
  const CappedShear free = capped_shear(0.0, 0.005);
  const double largest = *std::max_element(free.inertial.begin(), free.inertial.end());
  const double smallest = *std::min_element(free.inertial.begin(), free.inertial.end());
  ASSERT_GT(smallest, 0.0);
  for (double r : free.rate) EXPECT_EQ(r, 1.0);

  // Above every inertial number of the shear: the same shear.
  const CappedShear loose = capped_shear(1.5 * largest, 0.005);
  EXPECT_EQ(loose.positions, free.positions);
  EXPECT_EQ(loose.inertial, free.inertial);

  // A third of the smallest: it binds throughout.
  const double cap = smallest / 3.0;
  const CappedShear bound = capped_shear(cap, 0.005);
  int checks = 0;
  for (std::size_t k = 0; k < bound.inertial.size(); ++k) {
    EXPECT_LT(bound.rate[k], 0.5) << "step " << bound.step[k];
    EXPECT_LT(bound.inertial[k], cap * 1.02) << "step " << bound.step[k];
    EXPECT_GT(bound.inertial[k], cap * 0.98) << "step " << bound.step[k];
    if (bound.step[k] % kInertialCheckEvery == 0) {
      ++checks;
      EXPECT_NEAR(bound.inertial[k] / cap, 1.0, 1e-12) << "step " << bound.step[k];
    }
  }
  EXPECT_GT(checks, 10);
  // The same strain at under half the rate takes over twice the time.
  EXPECT_GT(bound.time, 2.0 * free.time);
}

// A cap so low that it would stop the shear: the rate is held at its floor, R / 100.
TEST(LaboratoryShear, InertialCapHoldsTheRateAtItsFloorWhenTheCapWouldStopTheShear) {
  const CappedShear floor = capped_shear(1e-12, 2e-4);
  ASSERT_FALSE(floor.rate.empty());
  for (double r : floor.rate) EXPECT_EQ(r, kInertialRateFloor);
  EXPECT_GT(floor.inertial.back(), 1e-12);
  EXPECT_NEAR(floor.time, 2e-4 / kInertialRateFloor, 0.02 * 2e-4 / kInertialRateFloor);
}

// Stresses that do not depend on numerical choices (manual/physics.md, Stresses and measurements):
// the boundary stress is the Love-Weber stress plus the dynamic stress; damping measured against
// the field the walls impose carries no load, so inside and boundary agree; the drained lateral
// servo holds sigma3 under every damping mode; a consolidated sample stays at its pressure when the
// walls stop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "analysis/soil.hpp"
#include "boundary/servo.hpp"
#include "test_laboratory_scene.hpp"
#include "util/error.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

constexpr double kSigma3 = 200e3;

// One dense 200-grain sample consolidated at 200 kPa (frictionless consolidation, local damping
// 0.7), made once and copied into each test.
const Simulation& consolidated_sample() {
  static LabSample* lab = [] {
    auto* made = new LabSample;
    make_study_sample(made->sim, 200, 11);
    if (!consolidate(made->sim, kSigma3, 0.0)) throw Error("the test sample did not consolidate");
    return made;
  }();
  return lab->sim;
}

struct StressRow {
  double ea;
  Stress2 inside, dynamic, boundary;
};

// Shears a copy of the sample (drained at kSigma3, rate 1/s as the decks) to `strain` with the
// given contact settings, recording the stresses every `every` steps.
std::vector<StressRow> drained_shear(LabSample& lab, const ContactSettings& contact, double strain,
                                     long every, double rate = 1.0) {
  Simulation& sim = lab.sim;
  copy_state(consolidated_sample(), sim);
  sim.set_contact(contact);
  std::vector<StressRow> rows;
  long steps = 0;
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    if (++steps % every) return;
    rows.push_back(
        {lab_strains(s).axial, love_weber_stress(s), dynamic_stress(s), boundary_stress(s)});
  }));
  ShearOptions options;
  options.rate = rate;
  options.strain = strain;
  options.sigma3 = kSigma3;
  shear(sim, options);
  return rows;
}

ContactSettings local_damping(double alpha, DampingFrame frame) {
  ContactSettings c;
  c.damping = Damping::Local;
  c.local_alpha = alpha;
  c.frame = frame;
  return c;
}

}  // namespace

// The pair terms of sum_p sum_c f (x) x_c cancel, so the walls carry exactly the Love-Weber
// stress plus sum_p F_p (x) x_p / (A t): checked where the dynamic term is largest, with local
// damping on the absolute velocity, whose rectified forces carry part of the load.
TEST(StressAgreement, BoundaryIsLoveWeberPlusDynamicStressOnEveryRow) {
  LabSample lab;
  const auto rows = drained_shear(lab, local_damping(0.7, DampingFrame::Absolute), 0.02, 1000);
  ASSERT_GT(rows.size(), 10u);
  double largest_dynamic = 0.0;
  for (const StressRow& r : rows) {
    if (r.ea < 0.01) continue;
    const double p = mean_stress(r.boundary);
    // The wall force acts at the overlap centroid, half a penetration depth inside the wall
    // line: the identity holds to about depth / width, 1e-4.
    EXPECT_NEAR(r.inside.xx + r.dynamic.xx, r.boundary.xx, 1e-3 * p) << "ea " << r.ea;
    EXPECT_NEAR(r.inside.yy + r.dynamic.yy, r.boundary.yy, 1e-3 * p) << "ea " << r.ea;
    largest_dynamic = std::max(largest_dynamic, std::fabs(r.dynamic.yy) / p);
  }
  EXPECT_GT(largest_dynamic, 0.005) << "absolute damping should carry a visible part of the load";
}

// Damping against the imposed field acts on the fluctuations only: the stress inside the
// sample and the stress on the walls agree within 1% on every row after 1% axial strain, and
// the dynamic stress is several times smaller than with absolute damping.
TEST(StressAgreement, RelativeDampingKeepsInsideAndBoundaryWithinOnePercent) {
  LabSample relative_lab, absolute_lab;
  const auto relative =
      drained_shear(relative_lab, local_damping(0.7, DampingFrame::Relative), 0.02, 1000);
  const auto absolute =
      drained_shear(absolute_lab, local_damping(0.7, DampingFrame::Absolute), 0.02, 1000);
  double relative_dynamic = 0.0, absolute_dynamic = 0.0;
  for (const StressRow& r : relative) {
    if (r.ea < 0.01) continue;
    EXPECT_NEAR(r.inside.xx / r.boundary.xx, 1.0, 0.01) << "ea " << r.ea;
    EXPECT_NEAR(r.inside.yy / r.boundary.yy, 1.0, 0.01) << "ea " << r.ea;
    relative_dynamic += std::fabs(r.dynamic.yy);
  }
  for (const StressRow& r : absolute)
    if (r.ea >= 0.01) absolute_dynamic += std::fabs(r.dynamic.yy);
  EXPECT_GT(absolute_dynamic, 3.0 * relative_dynamic);
}

class DrainedServo : public ::testing::TestWithParam<ContactSettings> {};

// The lateral walls hold sigma3 through a drained shear whatever the damping: the gain counts
// the contacts, and the integral action removes the standing error of walls that must keep
// moving as the sample dilates. Every 50th step is within 2%. With viscous damping the servo
// acts on the springs' part of the wall stress (boundary/servo.hpp); the stick-slip collapses
// of a 200-grain sample still move the wall stress most there: on this sample every 5th step
// is within 2.6% (1.7% on every 50th), and on one of four packings tried a slip event that
// drops q by 18% in 200 steps took it to 5.3%, and above 2% for about 240 steps.
TEST_P(DrainedServo, HoldsSigma3) {
  LabSample lab;
  const auto rows = drained_shear(lab, GetParam(), 0.03, 50);
  ASSERT_GT(rows.size(), 100u);
  double worst = 0.0, sum = 0.0, sum2 = 0.0;
  for (const StressRow& r : rows) {
    const double deviation = r.boundary.xx / kSigma3 - 1.0;
    worst = std::max(worst, std::fabs(deviation));
    sum += deviation;
    sum2 += deviation * deviation;
  }
  const double n = static_cast<double>(rows.size());
  EXPECT_LT(std::fabs(sum / n), 0.003);
  EXPECT_LT(std::sqrt(sum2 / n), 0.012);
  EXPECT_LT(worst, 0.02);
}

namespace {
ContactSettings viscous(double zeta) {
  ContactSettings c;
  c.damping = Damping::Viscous;
  c.viscous_zeta = zeta;
  return c;
}
}  // namespace

INSTANTIATE_TEST_SUITE_P(DampingModes, DrainedServo,
                         ::testing::Values(local_damping(0.3, DampingFrame::Relative),
                                           local_damping(0.7, DampingFrame::Relative),
                                           viscous(0.3)),
                         [](const auto& info) {
                           return info.param.damping == Damping::Viscous
                                      ? std::string("Viscous03")
                                      : "Local0" + std::to_string(static_cast<int>(
                                                       std::lround(info.param.local_alpha * 10)));
                         });

// Consolidation ends with the walls still and the sample in equilibrium at the target: holding
// the walls for another 20,000 steps moves neither wall stress by more than the tolerance. With
// absolute damping (where a sample that converged while the walls still pushed was seen to
// relax by 3.7% once they stopped).
TEST(ConsolidationEquilibrium, StressesHoldWithinToleranceWhenTheWallsStop) {
  LabSample lab;
  Simulation& sim = lab.sim;
  make_study_sample(sim, 150, 5);
  sim.modify_contact([&](ContactSettings& c) { c.frame = DampingFrame::Absolute; });
  const double tolerance = 0.01;
  ASSERT_TRUE(consolidate(sim, kSigma3, 0.0, tolerance));
  double worst = 0.0;
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    for (int pair : {kPairX, kPairY})
      worst = std::max(worst, std::fabs(pair_stress(s.walls(), pair, s.thickness()) / kSigma3 - 1));
  }));
  sim.run(20000);
  EXPECT_LT(worst, tolerance);
}

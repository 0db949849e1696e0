// The inertial cap of a shear on a sample that liquefies: the moment the particles' mean stress
// falls so low that the cap would stop the shear, the rate is held at its floor (R/100) and a
// warning says so then, once, with the step and the strain; the progress line's time left is
// that of the rate in force, not of R.
#include <string>

#include "fixture.hpp"
#include "sim/laboratory.hpp"

namespace {

const char* const kSample =
    "units si\n"
    "shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3\n"
    "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
    "contact linear damping local 0.7\n"
    "walls box 0 0.008 0 0.008\n"
    "create_particles random 6 shapes sq material m seed 3\n"
    "timestep auto 0.1\n"
    "thermo 0\n"
    "consolidate 100e3\n";

std::size_t count(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_F(DeckTest, InertialFloorIsWarnedWhenItBindsAndTheTimeLeftFollowsTheRateInForce) {
  run(kSample);
  polydem::Simulation& s = sim();
  const long start = s.step();
  // A sample that liquefies at its 300th step: the mean stress the cap reads falls from 100 kPa
  // (under the cap's limit at this rate) to nothing.
  const auto liquefying = [start](const polydem::Simulation& at) {
    return at.step() < start + 300 ? 100e3 : 0.0;
  };
  polydem::ShearOptions options;
  options.rate = 5.0;
  options.strain = 0.01;
  options.drainage = polydem::Drainage::Drained;
  options.sigma3 = 100e3;
  options.max_inertial = 1e-3;
  polydem::ShearStage stage(options, liquefying);
  clear_output();
  s.run(1000, &stage);
  // The cap checks every 100th step of the clock; the floor binds from the first at or after
  // start + 300.
  long first = -1, floor_checks = 0;
  for (long step = start + 300; step <= start + 1000; ++step) {
    if (step % polydem::kInertialCheckEvery != 0) continue;
    if (first < 0) first = step;
    ++floor_checks;
  }
  EXPECT_EQ(stage.floor_checks(), floor_checks);
  EXPECT_EQ(count(output(), "holds the axial rate at its floor"), 1u) << output();
  const std::size_t at = output().find(
      "WARNING: shear: the inertial cap 0.001 holds the axial "
      "rate at its floor 0.05 /s (0.01 of the rate) from step " +
      std::to_string(first) + ", axial strain 0.00");
  EXPECT_NE(at, std::string::npos) << output();
  // Strain still to go at the floor's rate, not at R: a hundred times the steps.
  const double dt = s.timestep();
  const double left = options.strain - polydem::shear_axial_strain(s);
  ASSERT_GT(left, 0.0);
  EXPECT_DOUBLE_EQ(s.lab().axial_rate, 0.05);
  EXPECT_DOUBLE_EQ(stage.steps_left(s), left / (0.05 * dt));
  // 1000 steps in 2 s: the time left is those steps at 2 ms each.
  EXPECT_DOUBLE_EQ(s.time_left(&stage, 1000, 5000, 2.0), left / (0.05 * dt) * 2e-3);
  // Without a stage's pace, the time so far scaled by the fraction done.
  EXPECT_DOUBLE_EQ(s.time_left(nullptr, 1000, 5000, 2.0), 8.0);
}

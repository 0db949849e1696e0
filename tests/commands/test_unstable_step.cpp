// The time step at its stability limit (manual/commands/timestep.md): the multi-contact
// estimate (thermo dtmulti) against the measured limit of a dense sample sheared drained, the
// unstable-step guard that stops a run beyond it, and the refusals and warnings of settings
// beyond it.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "analysis/measure.hpp"
#include "analysis/soil.hpp"
#include "fixture.hpp"

namespace {

// N study polygons in a 1:2 box of the study's proportions (1000 in 7 x 14 cm), consolidated
// frictionless to 200 kPa, as examples/study/sample.in makes them; then the shear's contact law.
std::string dense_sample(int grains, int seed) {
  const double width = 0.07 * std::sqrt(grains / 1000.0);
  std::ostringstream os;
  os << "units si\nthickness 1.0\ninclude " << POLYDEM_SOURCE_DIR << "/examples/study/shapes.in\n"
     << "material sand density 2650 kn 2.0e8 ks 1.0e8 friction 0.5\n"
     << "contact linear damping local 0.7\n"
     << "walls box 0 " << width << " 0 " << 2.0 * width << " friction 0.0\n"
     << "create_particles random " << grains
     << " shapes A10 A08 A06 B10 B08 B06 C10 C08 C06 material sand seed " << seed << "\n"
     << "timestep auto 0.1\nthermo 0\nconsolidate 200e3 friction 0.0\n"
     << "contact linear damping viscous 0.3\nrun 0\n";
  return os.str();
}

std::string fixed_step(double dt) {
  char text[64];
  std::snprintf(text, sizeof text, "timestep %.17g\n", dt);
  return text;
}

const char* kShear = "drained\nshear axial rate 1.0 strain 0.005 sigma3 200e3\n";

}  // namespace

class UnstableStep : public DeckTest {
protected:
  // The error of a shear from the consolidated sample at `step` ("" when it finished).
  std::string shear_error(const std::string& restart, const std::string& step) {
    try {
      run("read_restart " + restart + "\n" + step + kShear);
    } catch (const polydem::Error& e) {
      return e.what();
    }
    return "";
  }
};

class UnstableStepValidation : public UnstableStep {};  // a long run: ctest label validation

// The estimate within 1.5 of the limit, both ways: at the estimate / 1.5 the shear is stable
// (q and the kinetic energy as at the default step), at the estimate x 1.5 the guard stops it.
// Were the estimate more than 1.5 times the limit the first run would go wrong; were it less than
// 1 / 1.5 of it the second would pass.
TEST_F(UnstableStepValidation, MultiContactEstimateIsWithinOneAndAHalfOfTheMeasuredLimit) {
  run(dense_sample(150, 7));
  const double estimate = sim().multi_contact_timestep();
  const double single = sim().critical_timestep();
  ASSERT_GT(estimate, 0.0);
  const std::string restart = write_file("dense.h5", "");
  run("write_restart " + restart + "\n");

  ASSERT_EQ(shear_error(restart, "timestep auto 0.1\n"), "");
  const double q_reference = polydem::deviator_stress(polydem::love_weber_stress(sim()));
  const double ke_reference = polydem::kinetic_energy(sim());

  ASSERT_EQ(shear_error(restart, fixed_step(estimate / 1.5)), "");
  const double q_below = polydem::deviator_stress(polydem::love_weber_stress(sim()));
  const double ke_below = polydem::kinetic_energy(sim());

  const std::string above = shear_error(restart, fixed_step(estimate * 1.5));
  std::printf(
      "  dtcrit %.4g s, dtmulti %.4g s (%.3f of it); q at 0.5%%: %.1f kPa (S = 0.1), %.1f kPa "
      "(dtmulti / 1.5), ke %.3g J, %.3g J\n",
      single, estimate, estimate / single, q_reference / 1e3, q_below / 1e3, ke_reference,
      ke_below);
  EXPECT_NEAR(q_below, q_reference, 0.02 * q_reference);
  EXPECT_LT(ke_below, 3.0 * ke_reference);
  EXPECT_NE(above.find(": the time step is unstable: over the last 20 steps"), std::string::npos)
      << above;
}

TEST_F(UnstableStep, ADeckAtTwiceTheEstimateStopsWithTheGuardsMessage) {
  run(dense_sample(60, 3));
  const double estimate = sim().multi_contact_timestep();
  ASSERT_GT(estimate, 0.0);
  const std::string restart = write_file("dense.h5", "");
  run("write_restart " + restart + "\n");
  // The normal shear: the guard stays silent.
  EXPECT_EQ(shear_error(restart, "timestep auto 0.1\n"), "");
  const std::string message = shear_error(restart, fixed_step(2.0 * estimate));
  EXPECT_NE(message.find("test.in:"), std::string::npos) << message;
  EXPECT_NE(message.find(": the time step is unstable: over the last 20 steps the kicks reversed "
                         "and grew the motion of "),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("times the multi-contact estimate"), std::string::npos) << message;
  EXPECT_NE(message.find("reduce the time step"), std::string::npos) << message;
}

TEST_F(UnstableStep, AFixedStepAboveTheEstimateWarnsAtTheRunsStart) {
  run(dense_sample(60, 3));
  const double estimate = sim().multi_contact_timestep();
  ASSERT_GT(estimate, 0.0);
  clear_output();
  run(fixed_step(0.9 * estimate) + "run 0\n");
  EXPECT_EQ(output().find("times the multi-contact estimate"), std::string::npos) << output();
  run(fixed_step(1.2 * estimate) + "run 0\n");
  EXPECT_NE(output().find("WARNING: step "), std::string::npos) << output();
  EXPECT_NE(output().find(": the fixed time step "), std::string::npos) << output();
  EXPECT_NE(output().find(" times the multi-contact estimate "), std::string::npos) << output();
}

TEST_F(DeckTest, AutoTimestepAboveTheMeasuredLimitIsRefusedWithTheReason) {
  run("timestep auto 0.3\n");
  EXPECT_TRUE(sim().timestep_is_auto());
  EXPECT_DOUBLE_EQ(sim().timestep_safety(), 0.3);
  expect_error("\n\ntimestep auto 0.5\n",
               R"(test\.in:3: timestep: timestep auto 0\.5: SAFETY above 0\.3 is beyond the )"
               R"(stability limit of dense samples)");
  EXPECT_DOUBLE_EQ(sim().timestep_safety(), 0.3) << "a refused setting changes nothing";
  expect_error("timestep auto 2\n", "safety must be in");
}

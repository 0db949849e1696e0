// permeability [target K] (manual/commands/permeability.md), the thermo keywords kx and ky, and
// `undrained cylinder ... pipes throat`.
#include <cmath>
#include <regex>
#include <sstream>

#include "analysis/thermo.hpp"
#include "fixture.hpp"
#include "fluid/permeability.hpp"
#include "sim/pore_pressure.hpp"

namespace {

const char* const kSample =
    "include " POLYDEM_SOURCE_DIR
    "/examples/study/shapes.in\n"
    "material sand density 2650 kn 2.0e8 ks 1.0e8 friction 0.5\n"
    "contact linear damping local 0.7\n"
    "walls box 0 0.02 0 0.02\n"
    "create_particles random 40 shapes A10 A08 A06 B10 B08 B06 C10 C08 C06 material sand seed 4\n"
    "timestep auto 0.1\n"
    "thermo 0\n";

// The numbers after `name` in the last line of `text` that has it.
double number_after(const std::string& text, const std::string& name) {
  const std::regex pattern(name + " ([-+0-9.eE]+)");
  double value = NAN;
  for (std::sregex_iterator it(text.begin(), text.end(), pattern), end; it != end; ++it)
    value = std::stod((*it)[1].str());
  return value;
}

}  // namespace

// The printed pipe diameter for a target gives that target when the next network has it: the
// mean of Kx and Ky is the target to the print's six digits (the diameter's, times 4). K = k rho_w
// g / mu_w.
TEST_F(DeckTest, PermeabilityGivesThePipesForATargetConductivity) {
  run(std::string(kSample) + "permeability target 3e-4\n");
  const std::string first = output();
  EXPECT_NE(first.find("permeability of the current sample's pore network"), std::string::npos)
      << first;
  EXPECT_NE(first.find("uniform pipes of 0.00045 m"), std::string::npos) << first;
  const double kx = number_after(first, "kx"), ky = number_after(first, "ky");
  EXPECT_GT(kx, 0.0);
  EXPECT_GT(ky, 0.0);
  EXPECT_NEAR(number_after(first, "Kx"), polydem::hydraulic_conductivity(kx),
              1e-5 * polydem::hydraulic_conductivity(kx));
  const double d = number_after(first, "pipes of");
  ASSERT_GT(d, 0.0);
  clear_output();
  std::ostringstream line;  // the printed diameter (six digits) as it was printed
  line.precision(17);
  line << "undrained cylinder kw 2.2e9 viscosity 1e-3 diameter " << d << " u0 10e3\n";
  run(line.str() + "permeability\n");
  const double mean_k = 0.5 * (number_after(output(), "Kx") + number_after(output(), "Ky"));
  EXPECT_NEAR(mean_k, 3e-4, 3e-4 * 2e-5);
  // The throat model is another network of the same sample.
  clear_output();
  run("undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 450e-6 u0 10e3 pipes throat\n"
      "permeability\n");
  EXPECT_NE(output().find("throat pipes of 0.00045 m"), std::string::npos) << output();
  EXPECT_NE(number_after(output(), "kx"), kx);
}

// During (and after) a cylinder shear the command reads the shear's own network, and so do the
// thermo keywords kx and ky; without one they are 0.
TEST_F(DeckTest, PermeabilityOfARunningNetworkIsItsThermoKeywords) {
  run(std::string(kSample) + "consolidate 100e3\n");
  double kx = -1.0;
  ASSERT_TRUE(polydem::thermo_value(sim(), "kx", kx));
  EXPECT_EQ(kx, 0.0);
  run("undrained cylinder kw 2.2e8 viscosity 1e-3 diameter 450e-6 u0 10e3 pipes throat\n"
      "shear axial rate 5.0 strain 0.001\n");
  clear_output();
  run("permeability\n");
  EXPECT_NE(output().find("permeability of the running pore network"), std::string::npos)
      << output();
  double ky = 0.0;
  ASSERT_TRUE(polydem::thermo_value(sim(), "kx", kx));
  ASSERT_TRUE(polydem::thermo_value(sim(), "ky", ky));
  const polydem::PorePressure* water = sim().find_force<polydem::PorePressure>();
  ASSERT_NE(water, nullptr);
  EXPECT_EQ(water->network().settings().pipes, polydem::PipeModel::kThroat);
  const polydem::Permeability k = polydem::network_permeability(water->network(), sim().walls());
  EXPECT_EQ(kx, k.kx);
  EXPECT_EQ(ky, k.ky);
  EXPECT_NEAR(number_after(output(), "kx"), kx, 1e-5 * kx);
}

TEST_F(DeckTest, PermeabilityAndThePipeModelCheckTheirArguments) {
  expect_error("permeability\n", R"(test\.in:1: permeability: .*needs)");
  run(kSample);
  expect_error("permeability target -1\n",
               R"(test\.in:1: permeability: target \(a hydraulic conductivity, m/s\) must be in)");
  expect_error("permeability target 1e9\n", "must be in");
  expect_error("permeability target\n", "keyword 'target' needs 1 value");
  expect_error("permeability depth 3\n", "unknown keyword 'depth'");
  expect_error("undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 450e-6 u0 10e3 pipes wide\n",
               R"(test\.in:1: undrained: pipes must be 'uniform' or 'throat', got 'wide')");
  run("undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 450e-6 u0 10e3 pipes uniform\n");
  EXPECT_EQ(sim().lab().cylinder.pipes, polydem::PipeModel::kUniform);
  run("undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 450e-6 u0 10e3 pipes throat\n");
  EXPECT_EQ(sim().lab().cylinder.pipes, polydem::PipeModel::kThroat);
}

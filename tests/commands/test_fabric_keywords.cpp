// The Rothenburg-Bathurst thermo keywords (an, at, thetac, thetan, thetat; ac): on a sheared
// sample they are the contacts' fit (analysis/fabric.hpp), in their ranges, and in a thermo row.
#include <cmath>
#include <string>
#include <utility>

#include "analysis/fabric.hpp"
#include "analysis/thermo.hpp"
#include "fixture.hpp"
#include "util/constants.hpp"

TEST_F(DeckTest, FabricKeywordsAreTheContactsFitInTheirRanges) {
  run("units si\n"
      "shape sq vertices -0.0005 -0.0005 0.0005 -0.0005 0.0005 0.0005 -0.0005 0.0005\n"
      "material sand density 2650 kn 2e8 ks 1e8 friction 0.5\n"
      "walls box 0 0.01 0 0.01\n"
      "create_particles random 30 shapes sq material sand seed 3\n"
      "contact linear damping local 0.7\n"
      "consolidate 100e3\n"
      "shear axial rate 5 strain 0.01 sigma3 100e3\n"
      "thermo_style custom step ac an at thetac thetan thetat\n"
      "run 0\n");
  const polydem::Fabric f = polydem::contact_fabric(sim());
  const std::pair<const char*, double> expected[] = {{"an", f.an},
                                                     {"at", f.at},
                                                     {"thetac", f.theta_c / polydem::kDegree},
                                                     {"thetan", f.theta_n / polydem::kDegree},
                                                     {"thetat", f.theta_t / polydem::kDegree}};
  for (const auto& [name, value] : expected) {
    double got = -1.0;
    ASSERT_TRUE(polydem::thermo_value(sim(), name, got)) << name;
    EXPECT_EQ(got, value) << name;
    EXPECT_TRUE(std::isfinite(got)) << name;
  }
  double ac = -1.0;
  ASSERT_TRUE(polydem::thermo_value(sim(), "ac", ac));
  EXPECT_NEAR(ac, f.ac, 1e-12);  // the fabric tensor's and the fit's are one estimator
  EXPECT_GT(f.ac, 0.0);
  EXPECT_GT(f.an, 0.0);
  for (double theta : {f.theta_c, f.theta_n, f.theta_t}) {
    EXPECT_GE(theta, 0.0);
    EXPECT_LT(theta, polydem::kPi);
  }
  EXPECT_NE(output().find("thetac"), std::string::npos) << output();
}

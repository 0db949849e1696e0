#include "fixture.hpp"

TEST_F(DeckTest, ContactChoosesLawAndDamping) {
  run("contact linear damping local 0.7\n");
  EXPECT_EQ(sim().contact().damping, polydem::Damping::Local);
  EXPECT_DOUBLE_EQ(sim().contact().local_alpha, 0.7);
  EXPECT_EQ(sim().contact().normal, polydem::NormalLaw::Depth);
  run("contact linear normal area damping viscous 0.2\n");
  EXPECT_EQ(sim().contact().normal, polydem::NormalLaw::Area);
  EXPECT_EQ(sim().contact().damping, polydem::Damping::Viscous);
  EXPECT_DOUBLE_EQ(sim().contact().viscous_zeta, 0.2);
  EXPECT_DOUBLE_EQ(sim().contact().tangential_ratio(), 0.2);  // the normal ratio by default
  run("contact linear damping viscous 0.3 tangential 0.1\n");
  EXPECT_DOUBLE_EQ(sim().contact().viscous_zeta, 0.3);
  EXPECT_DOUBLE_EQ(sim().contact().tangential_ratio(), 0.1);
  run("contact linear damping none\n");
  EXPECT_EQ(sim().contact().damping, polydem::Damping::None);
}

TEST_F(DeckTest, ContactRejectsUnknownLawsAndDamping) {
  expect_error("contact hertz\n", "contact law 'hertz' is unknown");
  expect_error("contact linear damping local\n", "damping must be");
  expect_error("contact linear damping local 1.5\n", "local damping must be in");
  expect_error("contact linear normal volume\n", "normal must be 'depth', 'area' or 'energy'");
  expect_error("contact linear damping viscous 0.3 tangential\n", "damping must be");
  expect_error("contact linear damping viscous 0.3 shear 0.1\n", "damping must be");
  expect_error("contact linear damping viscous 0.3 tangential 1\n",
               "tangential damping ratio must be in");
  expect_error("contact linear damping viscous 0.3 tangential -0.5\n",
               "tangential damping ratio must be in");
}

TEST_F(DeckTest, ContactChoosesTheEnergyLawTheContactDashpotAndTheElasticCap) {
  run("contact linear normal energy damping viscous 0.3 dashpot contact coulomb elastic\n");
  EXPECT_EQ(sim().contact().normal, polydem::NormalLaw::Energy);
  EXPECT_EQ(sim().contact().dashpot, polydem::DashpotStiffness::Contact);
  EXPECT_EQ(sim().contact().coulomb, polydem::CoulombCap::Elastic);
  EXPECT_DOUBLE_EQ(sim().contact().viscous_zeta, 0.3);
  // Each command sets every choice: what it does not name goes back to the default.
  run("contact linear damping viscous 0.3\n");
  EXPECT_EQ(sim().contact().normal, polydem::NormalLaw::Depth);
  EXPECT_EQ(sim().contact().dashpot, polydem::DashpotStiffness::Nominal);
  EXPECT_EQ(sim().contact().coulomb, polydem::CoulombCap::Total);
  run("contact linear dashpot nominal coulomb total\n");
  EXPECT_EQ(sim().contact().dashpot, polydem::DashpotStiffness::Nominal);
}

TEST_F(DeckTest, ContactRejectsUnknownDashpotAndCoulombChoicesAtTheirLine) {
  expect_error("contact linear normal energy\ncontact linear dashpot own\n",
               R"(test\.in:2: contact: dashpot must be 'nominal' or 'contact', got 'own')");
  expect_error("contact linear coulomb spring\n",
               R"(test\.in:1: contact: coulomb must be 'total' or 'elastic', got 'spring')");
  expect_error("contact linear coulomb\n", R"(test\.in:1: contact: )");
  expect_error("contact linear normal hertz\n",
               R"(test\.in:1: contact: normal must be 'depth', 'area' or 'energy', got 'hertz')");
}

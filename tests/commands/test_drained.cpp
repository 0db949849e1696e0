#include <cmath>

#include "analysis/thermo.hpp"
#include "fixture.hpp"

TEST_F(DeckTest, DrainedAndUndrainedSetTheNextShearMode) {
  run("undrained constant_volume\n");
  EXPECT_EQ(sim().lab().drainage, polydem::Drainage::ConstantVolume);
  run("drained\n");
  EXPECT_EQ(sim().lab().drainage, polydem::Drainage::Drained);
  expect_error("drained now\n", "drained: unexpected argument 'now'");
}

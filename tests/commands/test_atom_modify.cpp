#include "fixture.hpp"

TEST_F(DeckTest, AtomModifySortSetsTheIntervalAndTheBin) {
  EXPECT_EQ(sim().sort_every(), 1000);
  EXPECT_EQ(sim().sort_bin(), 0.0);
  run("atom_modify sort 250 2.5e-3\n");
  EXPECT_EQ(sim().sort_every(), 250);
  EXPECT_EQ(sim().sort_bin(), 2.5e-3);
  run("atom_modify sort 0 0\n");
  EXPECT_EQ(sim().sort_every(), 0);
}

TEST_F(DeckTest, AtomModifySortReordersStorageButNotIds) {
  run("units si\n"
      "shape sq vertices 0 0 1e-3 0 1e-3 1e-3 0 1e-3\n"
      "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
      "create_particles single sq 0.0105 0.0005\n"
      "create_particles single sq 0.0005 0.0005\n"
      "create_particles single sq 0.0055 0.0005\n"
      "atom_modify sort 1 0.001\n"
      "timestep 1e-7\n"
      "run 1\n");
  const polydem::Particles& p = sim().particles();
  // The three lie in a row along x, the longer side: storage runs from left to right.
  EXPECT_EQ(p.id, (std::vector<int>{2, 3, 1}));
  EXPECT_LT(p.position[0].x, p.position[1].x);
  EXPECT_LT(p.position[1].x, p.position[2].x);
  // `set particle 1` still means the first particle created (now stored last).
  run("set particle 1 vx 0.25\n");
  EXPECT_EQ(p.velocity[2].x, 0.25);
  EXPECT_EQ(p.velocity[0].x, 0.0);
}

TEST_F(DeckTest, AtomModifyRejectsBadInput) {
  expect_error("atom_modify map array\n", "unknown keyword 'map'");
  expect_error("atom_modify sort 100\n", "sort takes two values");
  expect_error("atom_modify sort -1 0\n", "NFREQ must be 0");
  expect_error("atom_modify sort 10 -1\n", "BINSIZE must be 0");
  expect_error("atom_modify sort x 0\n", R"(test\.in:1: atom_modify: )");
}

// WorkSplit: in each phase the parts cover every particle, or every pair, once, in consecutive
// ranges, whole particles' pairs to a part; a part measured slower gets less work at the next
// split, in its own phase only.
#include <gtest/gtest.h>

#include "sim/work_split.hpp"

using namespace polydem;

namespace {

// n particles in a row, each paired with its next two neighbours; every pair overlapping.
ContactList chain(int n) {
  ContactList c;
  std::vector<PairIndex> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < std::min(n, i + 3); ++j) pairs.push_back({i, j});
  c.replace_pairs(pairs);
  c.cost.assign(c.size(), 2);
  return c;
}

void expect_cover(const WorkSplit& s, const ContactList& c, long n) {
  ASSERT_GE(s.parts(), 1);
  EXPECT_EQ(s.first_particle(0), 0);
  EXPECT_EQ(s.last_particle(s.parts() - 1), n);
  EXPECT_EQ(s.first_pair(0), 0);
  EXPECT_EQ(s.last_pair(s.parts() - 1), static_cast<long>(c.size()));
  for (int t = 0; t < s.parts(); ++t) {
    EXPECT_LE(s.first_particle(t), s.last_particle(t));
    EXPECT_LE(s.first_pair(t), s.last_pair(t));
    if (t > 0) EXPECT_EQ(s.first_particle(t), s.last_particle(t - 1));
    if (t > 0) EXPECT_EQ(s.first_pair(t), s.last_pair(t - 1));
    // A particle's pairs all go to one part.
    const long k = s.first_pair(t);
    if (t > 0 && k > 0 && k < static_cast<long>(c.size()))
      EXPECT_NE(c.pairs[k].i, c.pairs[k - 1].i) << "part " << t;
  }
}

}  // namespace

TEST(WorkSplit, PartsCoverEveryParticleAndPairOnceInConsecutiveRanges) {
  for (int parts : {1, 2, 3, 7}) {
    const ContactList c = chain(1000);
    WorkSplit s;
    s.update(c, 1000, parts, true);
    EXPECT_EQ(s.parts(), parts);
    expect_cover(s, c, 1000);
    // Equal costs everywhere: equal parts, to a couple of particles (the chain's last particles
    // have fewer pairs).
    for (int t = 0; t < parts; ++t) {
      EXPECT_NEAR(s.last_particle(t) - s.first_particle(t), 1000.0 / parts, 2.0);
      EXPECT_NEAR(s.last_pair(t) - s.first_pair(t), c.size() / static_cast<double>(parts), 4.0);
    }
  }
}

TEST(WorkSplit, PairsThatOverlappedWeighMoreThanFarOnes) {
  ContactList c = chain(1000);
  for (std::size_t k = 0; k < c.size(); ++k) c.cost[k] = c.pairs[k].i < 500 ? 2 : 0;
  WorkSplit s;
  s.update(c, 1000, 2, true);
  expect_cover(s, c, 1000);
  // The pairs of the first half cost far more; the particle phase does not see pair costs.
  EXPECT_LT(c.pairs[s.last_pair(0)].i, 400);
  EXPECT_NEAR(s.last_particle(0), 500.0, 2.0);
}

TEST(WorkSplit, ASlowerPartGetsLessWorkAndTheSplitIsKeptBetweenRemakes) {
  const ContactList c = chain(1000);
  WorkSplit s;
  s.update(c, 1000, 2, true);
  const long middle = s.last_particle(0);
  const long pair_middle = s.last_pair(0);
  s.add_seconds(WorkSplit::kParticles, 0, 3.0);  // part 0 took three times as long as part 1
  s.add_seconds(WorkSplit::kParticles, 1, 1.0);
  s.add_seconds(WorkSplit::kPairs, 0, 1.0);  // the pair phase was balanced
  s.add_seconds(WorkSplit::kPairs, 1, 1.0);
  for (long k = 1; k < WorkSplit::kInterval; ++k) {
    s.update(c, 1000, 2, false);
    ASSERT_EQ(s.last_particle(0), middle) << "kept until the interval is over";
  }
  s.update(c, 1000, 2, false);
  expect_cover(s, c, 1000);
  EXPECT_NEAR(s.last_pair(0), pair_middle, 4.0);
  // Particles 0..499 cost three times as much as 500..999 (the measured time per particle of
  // their parts): equal halves of the cost put the boundary at x with 3 x = 3 (500 - x) + 500.
  EXPECT_NEAR(s.last_particle(0), 1000.0 / 3.0, 2.0);
}

TEST(WorkSplit, FewerThreadsOrAnotherListRemakeIt) {
  const ContactList c = chain(300);
  WorkSplit s;
  s.update(c, 300, 2, true);
  EXPECT_EQ(s.parts(), 2);
  s.update(c, 300, 1, false);
  EXPECT_EQ(s.parts(), 1);
  expect_cover(s, c, 300);
  const ContactList longer = chain(400);
  s.update(longer, 400, 1, false);
  expect_cover(s, longer, 400);
}

// The broad phase of the pore geometry: a query visits exactly the particles whose outline's box
// meets the query box, each once, in a packed sample and in an almost empty box; and the grid
// stays small when the box is much larger than its grains (a query over a long pore of such a
// box must not walk thousands of empty cells).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "fluid/packing.hpp"
#include "fluid/particle_bins.hpp"
#include "util/random.hpp"

using namespace polydem;
using polydem::test::Scene;

namespace {

bool box_meets(const Particles& particles, std::size_t i, Vec2 lo, Vec2 hi) {
  const Vec2* v = particles.outline(i);
  Vec2 blo = v[0], bhi = v[0];
  for (int k = 1; k < particles.vertex_count(i); ++k) {
    blo = {std::min(blo.x, v[k].x), std::min(blo.y, v[k].y)};
    bhi = {std::max(bhi.x, v[k].x), std::max(bhi.y, v[k].y)};
  }
  return blo.x <= hi.x && bhi.x >= lo.x && blo.y <= hi.y && bhi.y >= lo.y;
}

// Random query boxes, from a point to more than the whole box, also outside it: the visited
// particles are those of a search over all particles, none twice.
void expect_queries_exact(const Scene& s, unsigned seed) {
  const Vec2 lo{s.walls.position[kLeft], s.walls.position[kBottom]};
  const Vec2 hi{s.walls.position[kRight], s.walls.position[kTop]};
  const ParticleBins bins(s.particles, lo, hi);
  Random rng(seed);
  const Vec2 size = hi - lo;
  int nonempty = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double extent = std::pow(10.0, rng.uniform(-3.0, 0.3));
    const Vec2 a{lo.x + rng.uniform(-0.2, 1.2) * size.x, lo.y + rng.uniform(-0.2, 1.2) * size.y};
    const Vec2 b = a + Vec2{rng.uniform(0.0, extent) * size.x, rng.uniform(0.0, extent) * size.y};
    std::vector<int> visited;
    bins.for_each_near(a, b, [&](int p) { visited.push_back(p); });
    std::vector<int> expected;
    for (std::size_t i = 0; i < s.particles.size(); ++i)
      if (box_meets(s.particles, i, a, b)) expected.push_back(static_cast<int>(i));
    std::sort(visited.begin(), visited.end());
    EXPECT_TRUE(std::adjacent_find(visited.begin(), visited.end()) == visited.end())
        << "a particle visited twice, trial " << trial;
    EXPECT_EQ(visited, expected) << "trial " << trial;
    if (!expected.empty()) ++nonempty;
  }
  EXPECT_GT(nonempty, 20);  // the queries met particles, not only empty space
}

}  // namespace

TEST(ParticleBins, AQueryVisitsExactlyTheParticlesWhoseBoxMeetsIt) {
  expect_queries_exact(test::dense_packing(), 1);
  expect_queries_exact(test::random_fill(20, 0.2, 0.15, 5), 2);  // about 150 grain sizes wide
}

TEST(ParticleBins, TheGridHasAboutFourCellsPerParticleInABoxMuchLargerThanItsGrains) {
  for (double width : {0.05, 0.2, 1.0, 1e3}) {
    const Scene s = test::random_fill(20, width, width, 3);
    ASSERT_EQ(s.particles.size(), 20u);
    const ParticleBins bins(s.particles, {0.0, 0.0}, {width, width});
    // side = max(2 r_max, sqrt(w h / 4n)); ceil adds at most one row and one column
    const double n4 = 4.0 * 20;
    EXPECT_LE(bins.cell_count(), n4 + 2.0 * std::sqrt(n4) + 1.0) << "box of " << width << " m";
  }
  // A packed sample keeps cells of twice the largest radius (as many as that makes).
  const Scene dense = test::dense_packing();
  double largest = 0.0;
  for (double r : dense.particles.radius) largest = std::max(largest, r);
  const Vec2 lo{dense.walls.position[kLeft], dense.walls.position[kBottom]};
  const Vec2 hi{dense.walls.position[kRight], dense.walls.position[kTop]};
  const ParticleBins bins(dense.particles, lo, hi);
  EXPECT_EQ(bins.cell_count(), static_cast<int>(std::ceil((hi.x - lo.x) / (2.0 * largest)) *
                                                std::ceil((hi.y - lo.y) / (2.0 * largest))));
}

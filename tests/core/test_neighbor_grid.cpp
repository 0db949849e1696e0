// The broad phase finds exactly the pairs whose bounding circles come within the skin (compared
// with the brute-force O(N^2) list), in memory bounded by the particle count whatever the
// spread: particles millions of sizes apart, tiny particles in a large box, coordinates whose
// differences overflow. A non-finite position is an error naming the particle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <regex>
#include <vector>

#include "core/neighbor_grid.hpp"
#include "core/shape.hpp"
#include "util/error.hpp"

namespace polydem {
namespace {

Shape square(double side) {
  const double h = 0.5 * side;
  return make_shape("square", {{-h, -h}, {h, -h}, {h, h}, {-h, h}});
}

Particles particles_at(const std::vector<Vec2>& positions, const Shape& shape) {
  Particles p;
  for (const Vec2& x : positions) p.add(shape, 0, 0, 1000.0, 1.0, x, 0.0);
  return p;
}

std::vector<PairIndex> brute_force_pairs(const Particles& p, double skin) {
  std::vector<PairIndex> pairs;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double reach = p.radius[i] + p.radius[j] + skin;
      if (norm2(p.position[j] - p.position[i]) < reach * reach)
        pairs.push_back({static_cast<std::int32_t>(i), static_cast<std::int32_t>(j)});
    }
  return pairs;
}

std::vector<PairIndex> grid_pairs(const Particles& p, double skin, NeighborGrid& grid) {
  grid.set_skin(skin);
  std::vector<PairIndex> pairs;
  grid.build(p, pairs);
  return pairs;
}

}  // namespace

TEST(NeighborGrid, TwoMillimetreSquaresFiveThousandKilometresApartNeedFewBuckets) {
  // The dense grid of this box would have 10^19 cells (a crash: a cell index beyond int).
  const Particles p = particles_at({{0, 0}, {5e6, 0}, {5e6, 0.0005}}, square(1e-3));
  NeighborGrid grid;
  const std::vector<PairIndex> pairs = grid_pairs(p, 1e-4, grid);
  EXPECT_EQ(pairs, brute_force_pairs(p, 1e-4));
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0], (PairIndex{1, 2}));
  EXPECT_LE(grid.buckets(), 8u);
}

TEST(NeighborGrid, NanometreSquaresTenMetresApart) {
  const Particles p = particles_at({{0, 0}, {10, 0}}, square(1e-9));
  NeighborGrid grid;
  EXPECT_TRUE(grid_pairs(p, 1e-10, grid).empty());
  EXPECT_LE(grid.buckets(), 4u);
}

TEST(NeighborGrid, MicrometreSquaresInALargeBoxUseMemoryBoundedByTheirNumber) {
  // 2,000 squares of 1 um spread over 0.1 m, in clusters: 10^10 dense cells (4 GB and 17 s,
  // or std::bad_alloc, before the grid was hashed); here at most 4N buckets.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> centre(0.0, 0.1), jitter(-3e-6, 3e-6);
  std::vector<Vec2> positions;
  for (int cluster = 0; cluster < 40; ++cluster) {
    const Vec2 c{centre(rng), centre(rng)};
    for (int k = 0; k < 50; ++k) positions.push_back(c + Vec2{jitter(rng), jitter(rng)});
  }
  const Particles p = particles_at(positions, square(1e-6));
  NeighborGrid grid;
  const std::vector<PairIndex> pairs = grid_pairs(p, 2e-7, grid);
  EXPECT_EQ(pairs, brute_force_pairs(p, 2e-7));
  EXPECT_GT(pairs.size(), 1000u) << "the clusters are dense: many candidate pairs";
  EXPECT_LE(grid.buckets(), 4 * p.size());
}

TEST(NeighborGrid, DensePackingMatchesBruteForce) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 0.03);
  std::vector<Vec2> positions;
  for (int k = 0; k < 600; ++k) positions.push_back({u(rng), u(rng)});
  const Particles p = particles_at(positions, square(1e-3));
  NeighborGrid grid;
  EXPECT_EQ(grid_pairs(p, 2e-4, grid), brute_force_pairs(p, 2e-4));
  EXPECT_LE(grid.buckets(), 2 * p.size()) << "a packed sample keeps the dense grid";
}

TEST(NeighborGrid, CoordinatesWhoseDifferenceOverflowsStillGiveTheRightPairs) {
  const double big = 0.9 * std::numeric_limits<double>::max();
  const Particles p =
      particles_at({{-big, 0}, {big, 0}, {0, 0}, {0.0005, 0}, {0, -big}}, square(1e-3));
  NeighborGrid grid;
  const std::vector<PairIndex> pairs = grid_pairs(p, 1e-4, grid);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0], (PairIndex{2, 3}));
}

TEST(NeighborGrid, NonFinitePositionIsAnErrorNamingTheParticle) {
  Particles p = particles_at({{0, 0}, {0.01, 0}, {0.02, 0}}, square(1e-3));
  p.position[1].y = std::numeric_limits<double>::quiet_NaN();
  NeighborGrid grid;
  std::vector<PairIndex> pairs;
  try {
    grid.build(p, pairs);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex("particle 2 has a position that is not a "
                                                       "finite number \\(0\\.01, nan\\)")))
        << e.what();
  }
  p.position[1] = {std::numeric_limits<double>::infinity(), 0.0};
  EXPECT_THROW(grid.build(p, pairs), Error);
}

}  // namespace polydem

// Separating edges (core/separation.hpp): whenever one is reported the polygons are apart by more
// than round-off, so polygon_overlap finds no overlap, and pairs clearly apart get one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/overlap.hpp"
#include "core/separation.hpp"
#include "core/shape.hpp"

namespace polydem {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Polygon = std::vector<Vec2>;

// The study's three outlines at three sizes (as bench/bench_overlap.cpp).
std::vector<Shape> study_shapes() {
  const Polygon a = {{0, 0}, {2.4, -0.3}, {3.2, 1.2}, {1.8, 2.6}, {-0.2, 1.6}};
  const Polygon b = {{0, 0}, {2.0, -0.4}, {3.4, 0.4}, {3.6, 1.6}, {1.6, 2.2}, {0.2, 1.4}};
  const Polygon c = {{0, 0}, {2.6, 0.2}, {2.2, 2.4}, {-0.2, 1.8}};
  std::vector<Shape> shapes;
  for (double scale : {1.0e-3, 0.8e-3, 0.6e-3}) {
    shapes.push_back(make_shape("A", a, scale));
    shapes.push_back(make_shape("B", b, scale));
    shapes.push_back(make_shape("C", c, scale));
  }
  return shapes;
}

Polygon placed(const Shape& s, Vec2 at, double angle) {
  Polygon p;
  for (const Vec2& v : s.vertices) p.push_back(at + rotate(v, angle));
  return p;
}

bool overlaps(const Polygon& a, const Polygon& b) {
  Overlap o;
  return polygon_overlap(a.data(), int(a.size()), b.data(), int(b.size()), o);
}

SeparatingEdge find(const Polygon& a, const Polygon& b) {
  return find_separating_edge(a.data(), int(a.size()), b.data(), int(b.size()));
}

bool separated(const Polygon& a, const Polygon& b, SeparatingEdge e) {
  return separated_by(a.data(), int(a.size()), b.data(), int(b.size()), e);
}

TEST(Separation, SquaresSideBySideAreSeparatedByTheFacingEdges) {
  const Polygon left = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Polygon right = {{1.5, 0}, {2.5, 0}, {2.5, 1}, {1.5, 1}};
  // Edge 1 of left (x = 1) and edge 3 of right (x = 1.5) both separate; the gap is 0.5 for both.
  EXPECT_TRUE(separated(left, right, 1 + 1));
  EXPECT_TRUE(separated(left, right, 1 + kMaxVertices + 3));
  EXPECT_FALSE(separated(left, right, 1 + 3));  // x = 0: right is on its inner side
  EXPECT_FALSE(separated(left, right, kNoSeparatingEdge));
  EXPECT_FALSE(separated(left, right, 1 + 4));  // no edge 4 of a square
  const SeparatingEdge e = find(left, right);
  EXPECT_TRUE(e == 1 + 1 || e == 1 + kMaxVertices + 3);
  // Swapped, the same edges with the owners exchanged.
  EXPECT_TRUE(separated(right, left, 1 + kMaxVertices + 1));
}

TEST(Separation, TouchingAndOverlappingPairsHaveNoSeparatingEdge) {
  const Polygon left = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Polygon touching = {{1, 0}, {2, 0}, {2, 1}, {1, 1}};
  const Polygon overlapping = {{0.9, 0.2}, {2, 0.2}, {2, 1.2}, {0.9, 1.2}};
  // A gap of 1e-13 of the size is below the margin: left to polygon_overlap.
  const Polygon nearly = {{1 + 1e-13, 0}, {2, 0}, {2, 1}, {1 + 1e-13, 1}};
  EXPECT_EQ(find(left, touching), kNoSeparatingEdge);
  EXPECT_EQ(find(left, overlapping), kNoSeparatingEdge);
  EXPECT_EQ(find(left, nearly), kNoSeparatingEdge);
  for (int e = 0; e < 4; ++e) {
    EXPECT_FALSE(separated(left, touching, SeparatingEdge(1 + e)));
    EXPECT_FALSE(separated(left, touching, SeparatingEdge(1 + kMaxVertices + e)));
  }
}

// 20,000 random pairs of the study's shapes with bounding circles overlapping, from deep overlaps
// to gaps of a tenth of a grain, far from the origin as in a sample: every reported edge is a
// pair polygon_overlap finds apart, and most pairs it finds apart get an edge.
TEST(Separation, ReportedEdgesNeverHideAnOverlapOnTwentyThousandRandomPairs) {
  const std::vector<Shape> shapes = study_shapes();
  std::mt19937_64 rng(30);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int apart = 0, found = 0, reused = 0;
  for (int n = 0; n < 20000; ++n) {
    const Shape& sa = shapes[rng() % shapes.size()];
    const Shape& sb = shapes[rng() % shapes.size()];
    const Vec2 origin{0.05 + 0.01 * unit(rng), 0.1 * unit(rng)};
    const double reach = sa.radius + sb.radius;
    const double distance = reach * (0.3 + 0.7 * unit(rng));
    const double direction = 2 * kPi * unit(rng);
    const Polygon a = placed(sa, origin, 2 * kPi * unit(rng));
    const Polygon b = placed(sb, origin + rotate({distance, 0.0}, direction), 2 * kPi * unit(rng));
    const bool overlap = overlaps(a, b);
    const SeparatingEdge e = find(a, b);
    if (e != kNoSeparatingEdge) {
      ++found;
      ASSERT_FALSE(overlap) << "pair " << n;
      ASSERT_TRUE(separated(a, b, e));
      // A small further motion (a step of a sheared sample moves a grain far less): the same
      // edge, if it still holds, still tells the truth.
      Polygon b_moved = b;
      for (Vec2& v : b_moved) v += Vec2{-1e-6, 1e-6};
      if (separated(a, b_moved, e)) {
        ++reused;
        ASSERT_FALSE(overlaps(a, b_moved)) << "pair " << n;
      }
    }
    // Every edge of either polygon: a separated one is never an overlapping pair.
    for (int k = 0; k < int(a.size()); ++k)
      if (separated(a, b, SeparatingEdge(1 + k))) ASSERT_FALSE(overlap);
    for (int k = 0; k < int(b.size()); ++k)
      if (separated(a, b, SeparatingEdge(1 + kMaxVertices + k))) ASSERT_FALSE(overlap);
    if (!overlap) ++apart;
  }
  // Two convex polygons apart always have a separating edge; only the touching ones (within the
  // margin) have none, and random pairs almost never touch.
  EXPECT_GT(apart, 3000);
  EXPECT_EQ(found, apart);
  EXPECT_GT(reused, found / 2);
}

}  // namespace
}  // namespace polydem

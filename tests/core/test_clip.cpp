// Clipping of convex polygons to triangles and convex regions: exact areas of simple cases, the
// boundary pieces and edge intervals that bound the intersection, and partitions (the pieces of
// a polygon over a triangulated region add up to the whole polygon).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/clip.hpp"
#include "core/overlap.hpp"

namespace polydem {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Polygon = std::vector<Vec2>;

Polygon regular(int n, double radius, Vec2 centre, double angle) {
  Polygon p;
  for (int k = 0; k < n; ++k) p.push_back(centre + rotate({radius, 0.0}, angle + 2 * kPi * k / n));
  return p;
}

double area_of(const Polygon& p) {
  double twice = 0.0;
  for (size_t i = 0; i < p.size(); ++i) twice += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * twice;
}

TEST(ClipToTriangle, UnitSquareCutByRightTriangleKeepsHalfAndReportsBothBoundaries) {
  const Polygon square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Vec2 tri[3] = {{0, 0}, {2, 0}, {0, 2}};  // hypotenuse x + y = 2 misses the square
  TriangleClip clip;
  ASSERT_TRUE(clip_polygon_to_triangle(square.data(), 4, tri, clip));
  EXPECT_NEAR(clip.area, 1.0, 1e-15);
  const Vec2 small[3] = {{0, 0}, {1, 0}, {0, 1}};  // the square's lower-left half
  ASSERT_TRUE(clip_polygon_to_triangle(square.data(), 4, small, clip));
  EXPECT_NEAR(clip.area, 0.5, 1e-15);
  EXPECT_NEAR(clip.centroid.x, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(clip.centroid.y, 1.0 / 3.0, 1e-15);
  // The square's boundary inside: the bottom and left edges (the triangle's legs lie on them,
  // the polygon's own edges come first), nothing else of the square.
  double length = 0.0;
  for (int k = 0; k < clip.boundary_count; ++k)
    length += norm(clip.boundary_to[k] - clip.boundary_from[k]);
  EXPECT_NEAR(length, 2.0, 1e-15);
  // The hypotenuse (edge 1 of the triangle) lies wholly inside the square.
  EXPECT_NEAR(clip.edge_from[1], 0.0, 1e-15);
  EXPECT_NEAR(clip.edge_to[1], 1.0, 1e-15);
}

TEST(ClipToTriangle, EdgeIntervalIsTheChordOfTheTriangleEdgeInsideThePolygon) {
  // A square [1, 2] x [-1, 1] crossed by the triangle's bottom edge (0,0) -> (4,0) from x = 1
  // to x = 2: parameters 1/4 .. 1/2.
  const Polygon square{{1, -1}, {2, -1}, {2, 1}, {1, 1}};
  const Vec2 tri[3] = {{0, 0}, {4, 0}, {0, 4}};
  TriangleClip clip;
  ASSERT_TRUE(clip_polygon_to_triangle(square.data(), 4, tri, clip));
  EXPECT_NEAR(clip.area, 1.0, 1e-15);
  EXPECT_NEAR(clip.edge_from[0], 0.25, 1e-15);
  EXPECT_NEAR(clip.edge_to[0], 0.5, 1e-15);
  EXPECT_EQ(clip.edge_from[2], clip.edge_to[2]);  // the left edge x = 0 misses the square
  // The square's own boundary inside: right, top and left sides of the upper half: the chord
  // vector from (1, 0) around to (2, 0) is (-1, 0) (counter-clockwise from the entry point).
  Vec2 chord;
  for (int k = 0; k < clip.boundary_count; ++k)
    chord += clip.boundary_to[k] - clip.boundary_from[k];
  EXPECT_NEAR(chord.x, -1.0, 1e-15);
  EXPECT_NEAR(chord.y, 0.0, 1e-15);
}

TEST(ClipToTriangle, PolygonInsideKeepsItsWholeBoundaryAndDisjointOrFlatGiveNothing) {
  const Polygon hexagon = regular(6, 0.1, {0.5, 0.5}, 0.3);
  const Vec2 tri[3] = {{0, 0}, {3, 0}, {0, 3}};
  TriangleClip clip;
  ASSERT_TRUE(clip_polygon_to_triangle(hexagon.data(), 6, tri, clip));
  EXPECT_NEAR(clip.area, area_of(hexagon), 1e-16);
  EXPECT_EQ(clip.boundary_count, 6);
  const Vec2 far[3] = {{5, 5}, {6, 5}, {5, 6}};
  EXPECT_FALSE(clip_polygon_to_triangle(hexagon.data(), 6, far, clip));
  const Vec2 flat[3] = {{0, 0}, {1, 1}, {2, 2}};
  EXPECT_FALSE(clip_polygon_to_triangle(hexagon.data(), 6, flat, clip));
  const Vec2 clockwise[3] = {{0, 0}, {0, 3}, {3, 0}};
  EXPECT_FALSE(clip_polygon_to_triangle(hexagon.data(), 6, clockwise, clip));
}

TEST(ClipToTriangle, PiecesOverATriangulatedSquareAddUpToThePolygon) {
  // The square [0, 1]^2 cut into four triangles by its centre; a rotated pentagon inside it.
  const Polygon pentagon = regular(5, 0.3, {0.45, 0.55}, 0.7);
  const Vec2 c{0.5, 0.5};
  const Vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  double area = 0.0;
  Vec2 chord, moment_sum;
  double boundary = 0.0;
  for (int k = 0; k < 4; ++k) {
    const Vec2 tri[3] = {corners[k], corners[(k + 1) % 4], c};
    TriangleClip clip;
    if (!clip_polygon_to_triangle(pentagon.data(), 5, tri, clip)) continue;
    area += clip.area;
    moment_sum += clip.area * clip.centroid;
    for (int s = 0; s < clip.boundary_count; ++s) {
      chord += clip.boundary_to[s] - clip.boundary_from[s];
      boundary += norm(clip.boundary_to[s] - clip.boundary_from[s]);
    }
  }
  EXPECT_NEAR(area, area_of(pentagon), 1e-15);
  EXPECT_NEAR(moment_sum.x / area, 0.45, 1e-14);
  EXPECT_NEAR(moment_sum.y / area, 0.55, 1e-14);
  EXPECT_NEAR(chord.x, 0.0, 1e-15);  // a closed boundary
  EXPECT_NEAR(chord.y, 0.0, 1e-15);
  EXPECT_NEAR(boundary, 10 * 0.3 * std::sin(kPi / 5), 1e-14);
}

TEST(ConvexIntersection, BoxesAndTrianglesHaveClosedFormAreas) {
  const Polygon a{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const Polygon b{{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  Vec2 centroid;
  EXPECT_NEAR(convex_intersection_area(a.data(), 4, b.data(), 4, &centroid), 1.0, 1e-15);
  EXPECT_NEAR(centroid.x, 1.5, 1e-15);
  EXPECT_NEAR(centroid.y, 1.5, 1e-15);
  // Two triangles forming a star of David: the hexagon in the middle has 2/3 of each's area.
  const Polygon up = regular(3, 1.0, {0, 0}, kPi / 2), down = regular(3, 1.0, {0, 0}, -kPi / 2);
  Vec2 out[kMaxVertices + kMaxClipperVertices];
  EXPECT_EQ(convex_intersection(up.data(), 3, down.data(), 3, out), 6);
  EXPECT_NEAR(convex_intersection_area(up.data(), 3, down.data(), 3), 2.0 / 3.0 * area_of(up),
              1e-15);
  const Polygon far{{10, 10}, {11, 10}, {11, 11}};
  EXPECT_EQ(convex_intersection_area(a.data(), 4, far.data(), 3), 0.0);
  EXPECT_EQ(convex_intersection(a.data(), 4, far.data(), 3, out), 0);
}

TEST(ConvexIntersection, AgreesWithPolygonOverlapOnRandomPairs) {
  // polygon_overlap and convex_intersection_area share the clipping kernel but not the code
  // around it (edge selection, canonical order): the areas agree to round-off.
  for (int k = 0; k < 200; ++k) {
    const Polygon p = regular(3 + k % 6, 1.0, {0, 0}, 0.1 * k);
    const Polygon q = regular(3 + (k / 6) % 5, 0.8,
                              {1.2 * std::cos(0.37 * k), 1.2 * std::sin(0.37 * k)}, 0.2 * k);
    Overlap ov;
    const bool touching = polygon_overlap(p.data(), int(p.size()), q.data(), int(q.size()), ov);
    const double area = convex_intersection_area(p.data(), int(p.size()), q.data(), int(q.size()));
    if (touching)
      EXPECT_NEAR(area, ov.area, 1e-14) << k;
    else
      EXPECT_LT(area, 1e-14) << k;
  }
}

}  // namespace
}  // namespace polydem

// The Delaunay triangulation behind the pore network: counts, orientation, empty circles.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/triangulation.hpp"
#include "util/error.hpp"
#include "util/random.hpp"

using namespace polydem;

namespace {
double orient(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); }

// > 0 when d lies inside the circle through the counter-clockwise a, b, c.
double in_circle(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const Vec2 ad = a - d, bd = b - d, cd = c - d;
  return norm2(ad) * cross(bd, cd) - norm2(bd) * cross(ad, cd) + norm2(cd) * cross(ad, bd);
}
}  // namespace

TEST(Triangulation, SquareWithCentreGivesFourTriangles) {
  const std::vector<Vec2> p{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}};
  const Triangulation t = delaunay_triangulation(p);
  ASSERT_EQ(t.triangles.size(), 4u);
  double area = 0.0;
  for (const auto& tri : t.triangles) area += 0.5 * orient(p[tri[0]], p[tri[1]], p[tri[2]]);
  EXPECT_NEAR(area, 1.0, 1e-15);
}

TEST(Triangulation, RandomPointsObeyEulerCountOrientationAndEmptyCircles) {
  Random rng(9);
  std::vector<Vec2> p;
  for (int k = 0; k < 300; ++k) p.push_back({rng.uniform(), rng.uniform()});
  // Four corners make the hull a square with exactly 4 hull vertices.
  p.push_back({-1, -1});
  p.push_back({2, -1});
  p.push_back({2, 2});
  p.push_back({-1, 2});
  const Triangulation t = delaunay_triangulation(p);
  // Euler: a triangulation of n points with h on the hull has 2n - 2 - h triangles.
  EXPECT_EQ(t.triangles.size(), 2 * p.size() - 2 - 4);
  double area = 0.0;
  for (const auto& tri : t.triangles) {
    const double o = orient(p[tri[0]], p[tri[1]], p[tri[2]]);
    EXPECT_GT(o, 0.0);
    area += 0.5 * o;
    for (std::size_t k = 0; k < p.size(); k += 7)
      EXPECT_LE(in_circle(p[tri[0]], p[tri[1]], p[tri[2]], p[k]), 1e-12);
  }
  EXPECT_NEAR(area, 9.0, 1e-12);
}

TEST(Triangulation, SamePointsSameTrianglesAndBadInputIsAnError) {
  std::vector<Vec2> p{{0, 0}, {2, 0.1}, {1, 1.5}, {0.2, 1.1}, {1.7, 1.2}, {0.9, 0.4}};
  const Triangulation a = delaunay_triangulation(p);
  const Triangulation b = delaunay_triangulation(p);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_THROW(delaunay_triangulation({{0, 0}, {1, 1}}), Error);
  EXPECT_THROW(delaunay_triangulation({{0, 0}, {1, 1}, {0, 0}, {1, 0}}), Error);
}

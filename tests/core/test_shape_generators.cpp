// The shapes made from a few numbers (core/shape.hpp): elongated regular polygons and seeded
// irregular convex ones, measured by what they claim (convexity, area, elongation, the spread of
// their corners, determinism).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/shape.hpp"
#include "util/constants.hpp"

using namespace polydem;

namespace {

// Every turn of the outline is to the left, by more than round-off.
bool strictly_convex(const Shape& s) {
  const std::size_t n = s.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = s.vertices[i], b = s.vertices[(i + 1) % n], c = s.vertices[(i + 2) % n];
    const double turn = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    if (!(turn > 1e-9 * s.radius * s.radius)) return false;
  }
  return true;
}

// The corners' interior angles once the x stretch E is undone (the isotropic polygon), their
// spread as (largest - smallest) / the regular polygon's interior angle.
double corner_spread(const Shape& s, double elongation) {
  const std::size_t n = s.vertices.size();
  std::vector<double> angles;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = s.vertices[(i + n - 1) % n], b = s.vertices[i], c = s.vertices[(i + 1) % n];
    const Vec2 u{(a.x - b.x) / elongation, a.y - b.y}, v{(c.x - b.x) / elongation, c.y - b.y};
    angles.push_back(std::atan2(std::abs(u.x * v.y - u.y * v.x), u.x * v.x + u.y * v.y));
  }
  const auto [lo, hi] = std::minmax_element(angles.begin(), angles.end());
  return (*hi - *lo) / (kPi * (static_cast<double>(n) - 2.0) / static_cast<double>(n));
}

}  // namespace

TEST(ShapeGenerators, AspectOneIsTheRegularPolygonBitForBit) {
  for (int n = kMinVertices; n <= kMaxVertices; ++n) {
    const Shape a = make_regular_shape("a", n, 0.7e-3);
    const Shape b = make_regular_shape("b", n, 0.7e-3, 1.0);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (std::size_t k = 0; k < a.vertices.size(); ++k) {
      EXPECT_EQ(a.vertices[k].x, b.vertices[k].x);
      EXPECT_EQ(a.vertices[k].y, b.vertices[k].y);
    }
    EXPECT_EQ(a.area, b.area);
    EXPECT_EQ(a.polar_moment, b.polar_moment);
    EXPECT_EQ(a.min_width, b.min_width);
    EXPECT_NEAR(shape_elongation(a), 1.0, 1e-12) << n;
  }
}

TEST(ShapeGenerators, StretchedRegularPolygonIsConvexWithAreaAndElongationOfItsAspect) {
  for (int n = kMinVertices; n <= kMaxVertices; ++n) {
    for (double aspect : {1.3, 2.0, 4.0, 10.0}) {
      const double r = 1e-3;
      const Shape s = make_regular_shape("s", n, r, aspect);
      EXPECT_TRUE(strictly_convex(s)) << n << " " << aspect;
      EXPECT_NEAR(s.area, aspect * 0.5 * n * r * r * std::sin(2 * kPi / n), 1e-14 * aspect * r * r);
      EXPECT_NEAR(shape_elongation(s), aspect, 1e-9 * aspect) << n << " " << aspect;
      EXPECT_NEAR(area_moments(s).xy, 0.0, 1e-12 * area_moments(s).xx);
      // Along x the stretched vertex (first on +x) is at A R.
      EXPECT_DOUBLE_EQ(s.vertices[0].x, aspect * r);
      EXPECT_DOUBLE_EQ(s.radius, aspect * r);
    }
  }
}

TEST(ShapeGenerators, RandomPolygonIsConvexWithTheStatedAreaAndElongation) {
  for (int n = kMinVertices; n <= kMaxVertices; ++n) {
    for (double elongation : {1.0, 1.5, 3.0}) {
      for (unsigned long long seed = 1; seed <= 20; ++seed) {
        RandomShapeSpec spec;
        spec.vertices = n;
        spec.radius = 1e-3;
        spec.elongation = elongation;
        spec.angularity = n == 3 ? 0.45 : 0.9;
        spec.seed = seed;
        const Shape s = make_random_shape("g", spec);
        ASSERT_EQ(s.vertices.size(), static_cast<std::size_t>(n));
        EXPECT_TRUE(strictly_convex(s)) << n << " " << seed;
        const Shape regular = make_regular_shape("r", n, spec.radius, elongation);
        EXPECT_NEAR(s.area, regular.area, 1e-12 * regular.area);
        EXPECT_NEAR(shape_elongation(s), elongation, 1e-9 * elongation) << n << " " << seed;
        EXPECT_NEAR(area_moments(s).xy, 0.0, 1e-9 * area_moments(s).xx);  // principal axis x
        EXPECT_GE(area_moments(s).xx, area_moments(s).yy * (1 - 1e-12));
      }
    }
  }
}

TEST(ShapeGenerators, RandomPolygonIsItsSeedsAlone) {
  RandomShapeSpec spec;
  spec.vertices = 8;
  spec.radius = 1e-3;
  spec.elongation = 1.4;
  spec.angularity = 0.6;
  spec.seed = 42;
  const Shape a = make_random_shape("a", spec);
  const Shape b = make_random_shape("b", spec);
  for (std::size_t k = 0; k < a.vertices.size(); ++k) {
    EXPECT_EQ(a.vertices[k].x, b.vertices[k].x);
    EXPECT_EQ(a.vertices[k].y, b.vertices[k].y);
  }
  spec.seed = 43;
  const Shape c = make_random_shape("c", spec);
  EXPECT_NE(a.vertices[0].x, c.vertices[0].x);
}

// Angularity 0: every corner of the isotropic polygon is the regular one's; the spread of the
// corners grows with the angularity (mean over 30 seeds).
TEST(ShapeGenerators, AngularitySetsHowUnequalTheCornersAre) {
  const int n = 8;
  double last = -1.0;
  for (double angularity : {0.0, 0.2, 0.5, 0.8}) {
    double mean = 0.0;
    for (unsigned long long seed = 1; seed <= 30; ++seed) {
      RandomShapeSpec spec{n, 1e-3, 2.0, angularity, seed};
      mean += corner_spread(make_random_shape("g", spec), 2.0) / 30.0;
    }
    if (angularity == 0.0) EXPECT_NEAR(mean, 0.0, 1e-9);
    EXPECT_GT(mean, last) << angularity;
    last = mean;
  }
  EXPECT_GT(last, 0.1);
}

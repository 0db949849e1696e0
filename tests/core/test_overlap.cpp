// Contact geometry of the overlap-area model: closed-form overlaps, symmetries, agreement with
// an independent boundary-integral reference, and freedom from NaN on degenerate pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/overlap.hpp"
#include "core/shape.hpp"

namespace polydem {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Polygon = std::vector<Vec2>;

Polygon box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

Polygon regular(int n, double radius, Vec2 centre, double angle = 0.0) {
  Polygon p;
  for (int k = 0; k < n; ++k) p.push_back(centre + rotate({radius, 0.0}, angle + 2 * kPi * k / n));
  return p;
}

// A square turned 45 degrees, exact vertices.
Polygon diamond(double radius, Vec2 centre) {
  return {centre + Vec2{radius, 0}, centre + Vec2{0, radius}, centre + Vec2{-radius, 0},
          centre + Vec2{0, -radius}};
}

Polygon moved(const Polygon& p, double angle, Vec2 shift) {
  Polygon q;
  for (const Vec2& v : p) q.push_back(rotate(v, angle) + shift);
  return q;
}

Polygon scaled(const Polygon& p, double factor) {
  Polygon q;
  for (const Vec2& v : p) q.push_back(v * factor);
  return q;
}

double area_of(const Polygon& p) {
  double twice = 0.0;
  for (size_t i = 0; i < p.size(); ++i) twice += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * twice;
}

Vec2 vertex_mean(const Polygon& p) {
  Vec2 sum;
  for (const Vec2& v : p) sum += v;
  return sum / double(p.size());
}

bool overlap(const Polygon& a, const Polygon& b, Overlap& out) {
  return polygon_overlap(a.data(), int(a.size()), b.data(), int(b.size()), out);
}

bool finite(const Overlap& o) {
  return std::isfinite(o.area) && std::isfinite(o.centroid.x) && std::isfinite(o.centroid.y) &&
         std::isfinite(o.normal.x) && std::isfinite(o.normal.y) && std::isfinite(o.chord);
}

// Independent reference: the overlap's boundary is the part of a's boundary inside b plus the
// part of b's boundary inside a. Each edge is clipped to the other polygon by its parameter
// interval (Cyrus-Beck), and the area and centroid follow from Green's theorem over the pieces,
// in long double about a's first vertex. The ends of a-pieces cut by b are the crossing points.
struct Reference {
  double area = 0.0;
  Vec2 centroid;
  std::vector<Vec2> crossings;
};

void add_pieces(const Polygon& edges, const Polygon& inside, Vec2 origin, long double& area2,
                long double& mx, long double& my, std::vector<Vec2>* crossings) {
  const size_t n = edges.size(), m = inside.size();
  for (size_t i = 0; i < n; ++i) {
    const long double px = edges[i].x - (long double)origin.x;
    const long double py = edges[i].y - (long double)origin.y;
    const long double dx = edges[(i + 1) % n].x - (long double)edges[i].x;
    const long double dy = edges[(i + 1) % n].y - (long double)edges[i].y;
    long double t_low = 0, t_high = 1;
    for (size_t k = 0; k < m; ++k) {
      const long double qx = inside[k].x - (long double)origin.x;
      const long double qy = inside[k].y - (long double)origin.y;
      const long double ex = inside[(k + 1) % m].x - (long double)inside[k].x;
      const long double ey = inside[(k + 1) % m].y - (long double)inside[k].y;
      // side(t) = cross(e, p + t d - q) >= 0
      const long double s0 = ex * (py - qy) - ey * (px - qx);
      const long double slope = ex * dy - ey * dx;
      if (slope == 0) {
        if (s0 < 0) t_high = -1;
      } else if (slope > 0) {
        t_low = std::max(t_low, -s0 / slope);
      } else {
        t_high = std::min(t_high, -s0 / slope);
      }
    }
    if (t_low >= t_high) continue;
    const long double x0 = px + t_low * dx, y0 = py + t_low * dy;
    const long double x1 = px + t_high * dx, y1 = py + t_high * dy;
    const long double c = x0 * y1 - x1 * y0;
    area2 += c;
    mx += (x0 + x1) * c;
    my += (y0 + y1) * c;
    if (crossings != nullptr) {
      if (t_low > 0) crossings->push_back({double(x0 + origin.x), double(y0 + origin.y)});
      if (t_high < 1) crossings->push_back({double(x1 + origin.x), double(y1 + origin.y)});
    }
  }
}

Reference reference_overlap(const Polygon& a, const Polygon& b) {
  long double area2 = 0, mx = 0, my = 0;
  Reference r;
  add_pieces(a, b, a[0], area2, mx, my, &r.crossings);
  add_pieces(b, a, a[0], area2, mx, my, nullptr);
  r.area = double(area2 / 2);
  if (area2 > 0) {
    r.centroid = {double(mx / (3 * area2) + a[0].x), double(my / (3 * area2) + a[0].y)};
  }
  return r;
}

// Convex polygon with vertices on an ellipse at sorted random angles (convex by construction).
Polygon random_convex(std::mt19937_64& rng, Vec2 centre, double size) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = 3 + int(unit(rng) * 8);  // 3..10
  std::vector<double> angles;
  while (int(angles.size()) < n) {
    const double t = 2 * kPi * unit(rng);
    bool apart = true;
    for (double u : angles) apart = apart && std::abs(std::remainder(t - u, 2 * kPi)) > 0.05;
    if (apart) angles.push_back(t);
  }
  std::sort(angles.begin(), angles.end());
  const double ax = size * (0.5 + unit(rng)), ay = size * (0.3 + unit(rng)),
               tilt = 2 * kPi * unit(rng);
  Polygon p;
  for (double t : angles) p.push_back(centre + rotate({ax * std::cos(t), ay * std::sin(t)}, tilt));
  return p;
}

double radius_about_mean(const Polygon& p) {
  const Vec2 m = vertex_mean(p);
  double r = 0;
  for (const Vec2& v : p) r = std::max(r, norm(v - m));
  return r;
}

// -------------------------------------------------------------------------------------------
// Closed-form overlaps

TEST(PolygonOverlap, FaceToFaceOverlapOfSquaresIsRectangle) {
  const double delta = 0.125;  // binary fractions: every value below is exact
  const Polygon a = box(0, 0, 1, 1), b = box(1 - delta, 0, 2 - delta, 1);
  Overlap o;
  ASSERT_TRUE(overlap(a, b, o));
  EXPECT_EQ(o.area, 1.0 * delta);  // A = w delta
  EXPECT_EQ(o.centroid, Vec2(1 - delta / 2, 0.5));
  EXPECT_EQ(o.normal, Vec2(1, 0));
  EXPECT_EQ(o.chord, 1.0);

  // A shallow, non-representable depth and faces of different length: A = w delta, w the
  // shorter face.
  const double depth = 1e-3;
  const Polygon big = box(0, 0, 2, 2), small = box(2 - depth, 0.5, 3 - depth, 1.5);
  ASSERT_TRUE(overlap(big, small, o));
  EXPECT_NEAR(o.area, depth, 1e-15);
  EXPECT_NEAR(o.centroid.x, 2 - depth / 2, 1e-15);
  EXPECT_NEAR(o.centroid.y, 1.0, 1e-15);
  EXPECT_EQ(o.normal, Vec2(1, 0));
  EXPECT_NEAR(o.chord, 1.0, 1e-15);
  EXPECT_NEAR(o.area / o.chord, depth, 1e-15) << "mean depth A / chord of a face contact";
  // The chord runs along the small square's face inside the big one, from (2, 0.5) to (2, 1.5).
  EXPECT_NEAR(o.chord_midpoint.x, 2.0, 1e-15);
  EXPECT_NEAR(o.chord_midpoint.y, 1.0, 1e-15);
  EXPECT_NEAR(o.normal_extent, depth, 1e-15);
}

TEST(PolygonOverlap, VertexIntoEdgeAreaGrowsAsDepthSquaredTimesTanHalfAngle) {
  // Triangle tip of half-angle alpha pushed a depth delta into the top face of a square: the
  // overlap is a triangle of half-width delta tan(alpha): A = delta^2 tan(alpha).
  const double alpha = kPi / 6, h = 1.0;
  for (double nominal : {1e-1, 1e-3, 1e-5}) {
    const double apex = 1 - nominal, delta = 1 - apex;  // the depth as represented
    const Polygon tip = {
        {0, apex}, {h * std::tan(alpha), apex + h}, {-h * std::tan(alpha), apex + h}};
    const Polygon square = box(-1, -1, 1, 1);
    Overlap o;
    ASSERT_TRUE(overlap(tip, square, o));
    const double k = std::tan(alpha);
    // A crossing point on an edge of length ~1 carries an absolute round-off of a few 1e-16:
    // relative 1e-12 for a deep tip, absolute 1e-15 (times the depth, for the area) when shallow.
    const double chord_tolerance = 1e-12 * delta + 1e-15;
    EXPECT_NEAR(o.area, delta * delta * k, 1e-12 * delta * delta * k + 1e-15 * delta) << delta;
    EXPECT_NEAR(o.chord, 2 * delta * k, chord_tolerance) << delta;
    EXPECT_NEAR(o.centroid.x, 0.0, 1e-15);
    EXPECT_NEAR(o.centroid.y, 1 - delta / 3, 1e-15);
    EXPECT_NEAR(o.normal.x, 0.0, 1e-15);
    EXPECT_NEAR(o.normal.y, -1.0, 1e-15) << "from the triangle (a) into the square (b)";
    // The depth law sees delta / 2: half the tip depth for a triangular overlap.
    EXPECT_NEAR(o.area / o.chord, delta / 2, chord_tolerance);
    // The chord lies on the square's top face, centred over the tip; the extent along the
    // normal is the tip's whole depth.
    EXPECT_NEAR(o.chord_midpoint.x, 0.0, 1e-15);
    EXPECT_NEAR(o.chord_midpoint.y, 1.0, 1e-15);
    EXPECT_NEAR(o.normal_extent, delta, chord_tolerance);
  }
}

TEST(PolygonOverlap, VertexToVertexOfRotatedSquaresIsSmallSquare) {
  // Diamonds (squares turned 45 degrees) tip to tip along x, overlapping by delta: the overlap
  // is a diamond of diagonal delta, A = delta^2 / 2, chord = the other diagonal = delta.
  const double r = 1.0, delta = 1.0 / 256;
  const Polygon a = diamond(r, {0, 0});
  const Polygon b = diamond(r, {2 * r - delta, 0});
  Overlap o;
  ASSERT_TRUE(overlap(a, b, o));
  EXPECT_NEAR(o.area, delta * delta / 2, 1e-15 * delta * delta);
  EXPECT_NEAR(o.centroid.x, r - delta / 2, 1e-15);
  EXPECT_NEAR(o.centroid.y, 0.0, 1e-15);
  EXPECT_NEAR(o.chord, delta, 1e-14 * delta);
  EXPECT_NEAR(o.normal.x, 1.0, 1e-15);
  EXPECT_NEAR(o.normal.y, 0.0, 1e-12);
}

TEST(PolygonOverlap, ParallelEdgesSlidingPartiallyGiveOverlapLengthTimesDepth) {
  const double delta = 1.0 / 64;
  const Polygon a = box(0, 0, 1, 1);
  Overlap o;
  // Faces aligned: normal exactly along the face normal.
  ASSERT_TRUE(overlap(a, box(0, 1 - delta, 1, 2 - delta), o));
  EXPECT_EQ(o.area, delta);
  EXPECT_EQ(o.normal, Vec2(0, 1));
  EXPECT_EQ(o.chord, 1.0);
  // A narrower face wholly over the other: same, with w the narrow face.
  ASSERT_TRUE(overlap(a, box(0.25, 1 - delta, 0.75, 2 - delta), o));
  EXPECT_EQ(o.area, 0.5 * delta);
  EXPECT_EQ(o.normal, Vec2(0, 1));
  EXPECT_EQ(o.chord, 0.5);
  // Sliding by s: A = (1 - |s|) delta. The corners of both squares are in the overlap, so the
  // crossing points are a corner of each (S1 = (1, 1 - delta), S2 = (s, 1) for s > 0) and the
  // normal is perpendicular to that slightly tilted chord.
  for (double s : {0.25, 0.5, 0.875, -0.5}) {
    ASSERT_TRUE(overlap(a, box(s, 1 - delta, 1 + s, 2 - delta), o)) << s;
    EXPECT_NEAR(o.area, (1 - std::abs(s)) * delta, 1e-15) << s;
    const Vec2 s1 = s > 0 ? Vec2(1, 1 - delta) : Vec2(0, 1 - delta);
    const Vec2 s2 = s > 0 ? Vec2(s, 1) : Vec2(1 + s, 1);
    EXPECT_NEAR(o.chord, norm(s2 - s1), 1e-15) << s;
    EXPECT_NEAR(dot(o.normal, s2 - s1), 0.0, 1e-15) << s;
    EXPECT_GT(o.normal.y, 0.99) << s;
    EXPECT_NEAR(norm(o.normal), 1.0, 1e-15);
  }
}

TEST(PolygonOverlap, PolygonWhollyInsideAnotherGivesTheSmallerAreaWithoutNaN) {
  const Polygon square = box(-0.5, -0.5, 0.5, 0.5);
  const Polygon pentagon = regular(5, 0.1, {0.2, 0.1}, 0.3);
  Overlap o;
  ASSERT_TRUE(overlap(square, pentagon, o));
  ASSERT_TRUE(finite(o));
  EXPECT_NEAR(o.area, area_of(pentagon), 1e-15);
  EXPECT_NEAR(o.centroid.x, 0.2, 1e-15);
  EXPECT_NEAR(o.centroid.y, 0.1, 1e-15);
  // No crossing points: normal along the line between the vertex means, chord = width across.
  const Vec2 direction =
      (vertex_mean(pentagon) - vertex_mean(square)) / norm(vertex_mean(pentagon));
  EXPECT_NEAR(o.normal.x, direction.x, 1e-14);
  EXPECT_NEAR(o.normal.y, direction.y, 1e-14);
  double low = 1e9, high = -1e9;
  for (const Vec2& v : pentagon) {
    low = std::min(low, dot(v, perp(direction)));
    high = std::max(high, dot(v, perp(direction)));
  }
  EXPECT_NEAR(o.chord, high - low, 1e-14);

  Overlap swapped;
  ASSERT_TRUE(overlap(pentagon, square, swapped));
  EXPECT_EQ(swapped.area, o.area);
  EXPECT_EQ(swapped.normal, -o.normal);

  // Concentric: the vertex means coincide exactly and the normal falls back to +x (a to b).
  ASSERT_TRUE(overlap(square, box(-0.25, -0.25, 0.25, 0.25), o));
  EXPECT_EQ(o.area, 0.25);
  EXPECT_EQ(o.normal, Vec2(1, 0));
  EXPECT_EQ(o.chord, 0.5);
  ASSERT_TRUE(overlap(box(-0.25, -0.25, 0.25, 0.25), square, o));
  EXPECT_EQ(o.normal, Vec2(-1, 0));

  // Identical polygons: the whole area; the normal is +x whichever is called a.
  ASSERT_TRUE(overlap(pentagon, pentagon, o));
  EXPECT_NEAR(o.area, area_of(pentagon), 1e-15);
  EXPECT_EQ(o.normal, Vec2(1, 0));
  EXPECT_TRUE(finite(o));
}

TEST(PolygonOverlap, PolygonMostlyInsideAnotherIsPushedOutThroughTheFaceItCrosses) {
  // A unit square 1.1 deep inside a big one's right face, 0.1 out of it: the chord is the
  // crossed face piece, the normal (big to small) points out through that face, and the mean
  // depth A / chord = 1.1 is how far the small square must move to come free.
  const Polygon big = box(0, 0, 10, 10), small = box(8.9, 4, 10.1, 5);
  Overlap o;
  ASSERT_TRUE(overlap(big, small, o));
  EXPECT_NEAR(o.area, 1.1, 1e-14);
  EXPECT_NEAR(o.chord, 1.0, 1e-14);
  EXPECT_NEAR(o.normal.x, 1.0, 1e-15);
  EXPECT_NEAR(o.normal.y, 0.0, 1e-15);
  EXPECT_NEAR(o.area / o.chord, 1.1, 1e-14);
}

TEST(PolygonOverlap, OutlinesWithoutThreeToSixteenVerticesAreNoContact) {
  const Polygon square = box(0, 0, 1, 1);
  Polygon many;
  for (int k = 0; k < 17; ++k) many.push_back(rotate({1.0, 0.0}, 2 * kPi * k / 17));
  Overlap o;
  EXPECT_FALSE(polygon_overlap(square.data(), 2, square.data(), 4, o));
  EXPECT_FALSE(overlap(square, many, o));
  EXPECT_FALSE(halfplane_overlap(many.data(), 17, {0, 0}, {0, 1}, o));
}

TEST(PolygonOverlap, TouchingWithZeroAreaIsNoContactAndLeavesResultUntouched) {
  Overlap sentinel;
  sentinel.area = -7.0;
  sentinel.chord = -3.0;
  const Polygon square = box(0, 0, 1, 1);
  const std::vector<Polygon> touching = {
      box(1, 0, 2, 1),                  // sharing an edge
      box(1, 0.5, 2, 1.5),              // sharing half an edge
      box(1, 1, 2, 2),                  // corner to corner
      {{0.5, 1}, {1.5, 2}, {-0.5, 2}},  // a tip on the top face
      diamond(0.5, {0.5, 1.5}),         // ... and a diamond's
  };
  for (const Polygon& other : touching) {
    Overlap o = sentinel;
    EXPECT_FALSE(overlap(square, other, o));
    EXPECT_FALSE(overlap(other, square, o));
    EXPECT_EQ(o.area, -7.0);
    EXPECT_EQ(o.chord, -3.0);
  }
}

TEST(PolygonOverlap, TouchingRotatedPolygonsGiveNoOrOnlyRoundOffOverlap) {
  // The mirror image of a polygon in the line of one of its edges touches it along that edge;
  // in rotated coordinates the mirror is off by round-off. Any overlap reported is a sliver.
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 2000; ++trial) {
    const Polygon a = random_convex(rng, {0.3, -0.2}, 1.0);
    const size_t k = trial % a.size();
    const Vec2 p = a[k], e = (a[(k + 1) % a.size()] - p) / norm(a[(k + 1) % a.size()] - p);
    Polygon mirror;
    for (auto it = a.rbegin(); it != a.rend(); ++it) {
      const Vec2 d = *it - p;
      mirror.push_back(p + e * (2 * dot(d, e)) - d);
    }
    Overlap o;
    if (overlap(a, mirror, o)) {
      EXPECT_TRUE(finite(o));
      EXPECT_LT(o.area, 1e-13 * area_of(a)) << trial;
      EXPECT_LT(o.area / o.chord, 1e-13) << trial << ": round-off depth";
    }
  }
}

TEST(PolygonOverlap, DisjointPolygonsAreNoContact) {
  Overlap o;
  EXPECT_FALSE(overlap(box(0, 0, 1, 1), box(3, 0, 4, 1), o));
  EXPECT_FALSE(overlap(regular(6, 1, {0, 0}), regular(5, 1, {1.5, 1.5}), o));
  // Not separated along the line between the vertex means (the early test cannot tell), but
  // separated by a gap of 0.5 along y: the clipping finds no overlap.
  const Polygon bar = box(0, 0, 10, 1), post = box(9, 1.5, 10, 11.5);
  EXPECT_FALSE(overlap(bar, post, o));
  EXPECT_FALSE(overlap(post, bar, o));
}

// -------------------------------------------------------------------------------------------
// Scale, size ratio and symmetries

TEST(PolygonOverlap, SmallPolygonAgainstAThousandTimesLargerOneIsExactInBothOrders) {
  // A square of side 2^-10 pressed 2^-20 into a unit square's top face (binary fractions).
  const double side = 1.0 / 1024, depth = 1.0 / (1024 * 1024);
  const Polygon big = box(0, 0, 1, 1), small = box(0.25, 1 - depth, 0.25 + side, 1 - depth + side);
  Overlap o, swapped;
  ASSERT_TRUE(overlap(big, small, o));
  ASSERT_TRUE(overlap(small, big, swapped));
  EXPECT_NEAR(o.area, side * depth, 1e-12 * side * depth);
  EXPECT_NEAR(o.chord, side, 1e-12 * side);
  EXPECT_NEAR(o.centroid.x, 0.25 + side / 2, 1e-15);
  EXPECT_NEAR(o.centroid.y, 1 - depth / 2, 1e-15);
  EXPECT_NEAR(o.normal.y, 1.0, 1e-15);
  EXPECT_EQ(swapped.area, o.area);
  EXPECT_EQ(swapped.normal, -o.normal);

  // Wholly inside: the small area, to round-off.
  const Polygon inside = box(0.5, 0.5, 0.5 + 1e-3, 0.5 + 1e-3);
  ASSERT_TRUE(overlap(big, inside, o));
  EXPECT_NEAR(o.area, 1e-6, 1e-6 * 1e-12);
}

TEST(PolygonOverlap, ScalingBothPolygonsScalesAreaBySquareAndLengthsLinearly) {
  const Shape a10 = make_shape("A10", {{0, 0}, {2.4, -0.3}, {3.2, 1.2}, {1.8, 2.6}, {-0.2, 1.6}});
  const Shape b10 =
      make_shape("B10", {{0, 0}, {2.0, -0.4}, {3.4, 0.4}, {3.6, 1.6}, {1.6, 2.2}, {0.2, 1.4}});
  const Polygon a = moved(a10.vertices, 0.4, {0.0, 0.0});
  const Polygon b = moved(b10.vertices, -1.1, {2.5, 0.7});
  Overlap unit;
  ASSERT_TRUE(overlap(a, b, unit));
  for (double factor : {1e-3, 1e3}) {
    Overlap o;
    ASSERT_TRUE(overlap(scaled(a, factor), scaled(b, factor), o)) << factor;
    EXPECT_NEAR(o.area, unit.area * factor * factor, 1e-12 * unit.area * factor * factor);
    EXPECT_NEAR(o.chord, unit.chord * factor, 1e-12 * unit.chord * factor);
    EXPECT_NEAR(norm(o.centroid - unit.centroid * factor), 0.0, 1e-12 * factor);
    EXPECT_NEAR(norm(o.normal - unit.normal), 0.0, 1e-12);
  }
}

TEST(PolygonOverlap, SwappingThePairKeepsAreaCentroidChordAndReversesNormalExactly) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int overlapping = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const Polygon a = random_convex(rng, {0, 0}, 1.0);
    const Polygon b = random_convex(rng, rotate({2.0 * unit(rng), 0.0}, 2 * kPi * unit(rng)), 1.0);
    Overlap ab, ba;
    const bool hit = overlap(a, b, ab);
    ASSERT_EQ(hit, overlap(b, a, ba));
    if (!hit) continue;
    ++overlapping;
    EXPECT_EQ(ab.area, ba.area);
    EXPECT_EQ(ab.centroid, ba.centroid);
    EXPECT_EQ(ab.chord, ba.chord);
    EXPECT_EQ(ab.chord_midpoint, ba.chord_midpoint);
    EXPECT_EQ(ab.normal_extent, ba.normal_extent);
    EXPECT_EQ(ab.normal, -ba.normal);
  }
  EXPECT_GT(overlapping, 1000);
}

TEST(PolygonOverlap, RotatingBothPolygonsRotatesNormalAndCentroid) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Polygon a = random_convex(rng, {0, 0}, 1.0);
    const Polygon b = random_convex(rng, rotate({1.5 * unit(rng), 0.0}, 2 * kPi * unit(rng)), 1.0);
    Overlap o;
    if (!overlap(a, b, o) || o.area < 1e-2 || o.chord < 0.05) continue;
    const double angle = 2 * kPi * unit(rng);
    Overlap r;
    ASSERT_TRUE(overlap(moved(a, angle, {}), moved(b, angle, {}), r));
    EXPECT_NEAR(r.area, o.area, 1e-12 * o.area);
    EXPECT_NEAR(r.chord, o.chord, 1e-12 * o.chord);
    EXPECT_NEAR(norm(r.normal - rotate(o.normal, angle)), 0.0, 1e-12);
    EXPECT_NEAR(norm(r.centroid - rotate(o.centroid, angle)), 0.0, 1e-12 * (1 + norm(o.centroid)));
    ++checked;
  }
  EXPECT_GT(checked, 500);
}

TEST(PolygonOverlap, TranslatingBothPolygonsMovesOnlyTheCentroid) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Polygon a = random_convex(rng, {0, 0}, 1.0);
    const Polygon b = random_convex(rng, rotate({1.5 * unit(rng), 0.0}, 2 * kPi * unit(rng)), 1.0);
    Overlap o;
    if (!overlap(a, b, o) || o.area < 1e-2 || o.chord < 0.05) continue;
    // Grains of 1 mm in a sample of 10 cm: shifts of up to 100 sizes.
    const Vec2 shift = {100 * (unit(rng) - 0.5), 100 * (unit(rng) - 0.5)};
    Overlap t;
    ASSERT_TRUE(overlap(moved(a, 0, shift), moved(b, 0, shift), t));
    // Shifting rounds each vertex to the ulp of the new coordinates (~1e-14 here).
    EXPECT_NEAR(t.area, o.area, 1e-12 * o.area);
    EXPECT_NEAR(t.chord, o.chord, 1e-12 * o.chord);
    EXPECT_NEAR(norm(t.normal - o.normal), 0.0, 1e-12);
    EXPECT_NEAR(norm(t.centroid - shift - o.centroid), 0.0, 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 500);
}

// -------------------------------------------------------------------------------------------
// Against the independent reference

TEST(PolygonOverlap, RandomConvexPairsMatchBoundaryIntegralReference) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int compared = 0, with_chord = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double size_b = trial % 4 == 0 ? 0.2 : 1.0;  // also unequal sizes
    const Polygon a = random_convex(rng, {0, 0}, 1.0);
    const Polygon b =
        random_convex(rng, rotate({2.5 * unit(rng), 0.0}, 2 * kPi * unit(rng)), size_b);
    const Reference ref = reference_overlap(a, b);
    Overlap o;
    const bool hit = overlap(a, b, o);
    const double smaller = std::min(area_of(a), area_of(b));
    if (ref.area > 1e-10 * smaller) {
      ASSERT_TRUE(hit) << trial << " reference area " << ref.area;
    }
    if (!hit) {
      EXPECT_LT(ref.area, 1e-12 * smaller) << trial;
      continue;
    }
    ++compared;
    ASSERT_TRUE(finite(o));
    // Relative to the overlap itself for overlaps that are not slivers; absolute below that.
    const double size2 = std::pow(std::min(radius_about_mean(a), radius_about_mean(b)), 2);
    const double tolerance = 1e-12 * std::max(ref.area, 1e-3 * size2);
    EXPECT_NEAR(o.area, ref.area, tolerance) << trial;
    EXPECT_NEAR(norm(o.centroid - ref.centroid), 0.0,
                1e-12 * std::max(1.0, 1e-3 * size2 / ref.area))
        << trial;
    EXPECT_NEAR(norm(o.normal), 1.0, 1e-14);
    if (ref.crossings.size() == 2) {
      const Vec2 chord = ref.crossings[1] - ref.crossings[0];
      if (norm(chord) < 1e-3) continue;
      ++with_chord;
      EXPECT_NEAR(o.chord, norm(chord), 1e-12 * norm(chord)) << trial;
      EXPECT_NEAR(dot(o.normal, chord) / norm(chord), 0.0, 1e-12) << trial;
      // For a pair of similar grains overlapping a little, a to b is also along the centre line.
      if (size_b == 1.0 && ref.area < 0.02 * smaller) {
        EXPECT_GT(dot(o.normal, vertex_mean(b) - vertex_mean(a)), 0.0) << trial;
      }
    } else if (ref.crossings.empty()) {
      EXPECT_NEAR(o.area, smaller, 1e-12 * smaller) << trial << ": one inside the other";
    }
  }
  EXPECT_GT(compared, 5000);
  EXPECT_GT(with_chord, 4000);
}

// -------------------------------------------------------------------------------------------
// Degenerate pairs

// Pairs built to sit on the edge of every branch: identical outlines, shared vertices, collinear
// edges, vertices on edges, copies shifted, turned or shrunk by round-off amounts.
Polygon degenerate_partner(std::mt19937_64& rng, const Polygon& a, int kind) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const size_t n = a.size();
  const size_t k = size_t(unit(rng) * n) % n;
  const Vec2 p = a[k], q = a[(k + 1) % n];
  const double tiny = std::pow(10.0, -16 + 10 * unit(rng)) * (unit(rng) < 0.5 ? -1 : 1);
  switch (kind) {
    case 0:
      return a;
    case 1:  // slid along its own edge: the edge lines coincide
      return moved(a, 0, (q - p) * (2 * unit(rng) - 1));
    case 2: {  // another polygon with a vertex exactly on a's vertex k
      Polygon b = random_convex(rng, {0, 0}, 0.3 + unit(rng));
      const Vec2 anchor = b[0];
      for (Vec2& v : b) v = v - anchor + p;
      return b;
    }
    case 3: {  // a vertex exactly at the (rounded) midpoint of a's edge
      Polygon b = random_convex(rng, {0, 0}, 0.3 + unit(rng));
      const Vec2 anchor = b[0], mid = (p + q) * 0.5;
      for (Vec2& v : b) v = v - anchor + mid;
      return b;
    }
    case 4:  // shifted by a round-off amount
      return moved(a, 0, rotate({tiny, 0}, 2 * kPi * unit(rng)));
    case 5: {  // turned by a round-off angle about a vertex
      Polygon b;
      for (const Vec2& v : a) b.push_back(p + rotate(v - p, tiny));
      return b;
    }
    case 6: {  // shrunk or grown by a round-off factor about a vertex (nested, sharing it)
      Polygon b;
      for (const Vec2& v : a) b.push_back(p + (v - p) * (1 + tiny));
      return b;
    }
    default: {  // pushed off along an edge normal by +-tiny: touching to round-off
      const Vec2 outward = Vec2{(q - p).y, -(q - p).x} / norm(q - p);
      Polygon b = scaled(a, -1.0);  // point reflection: an edge parallel to edge k
      const Vec2 opposite = b[k];   // reflected p, the far end of the parallel edge
      for (Vec2& v : b) v = v - opposite + q + outward * tiny;
      return b;
    }
  }
}

TEST(PolygonOverlap, NeverNaNOverAHundredThousandNearDegeneratePairs) {
  std::mt19937_64 rng(5);
  int hits = 0;
  for (int trial = 0; trial < 100000; ++trial) {
    const Polygon a = random_convex(rng, {0.1, 0.2}, 1.0);
    const int kind = trial % 8;
    const Polygon b = degenerate_partner(rng, a, kind);
    Overlap ab, ba;
    const bool hit = overlap(a, b, ab);
    ASSERT_EQ(hit, overlap(b, a, ba)) << trial;
    if (!hit) continue;
    ++hits;
    ASSERT_TRUE(finite(ab)) << trial << " kind " << kind;
    const double smaller = std::min(area_of(a), area_of(b));
    EXPECT_GT(ab.area, 0.0);
    EXPECT_LE(ab.area, smaller * (1 + 1e-12)) << trial << " kind " << kind;
    EXPECT_GE(ab.chord, 0.0);
    EXPECT_LE(ab.chord, 2 * (radius_about_mean(a) + radius_about_mean(b)));
    EXPECT_NEAR(norm(ab.normal), 1.0, 1e-14) << trial << " kind " << kind;
    EXPECT_EQ(ab.area, ba.area);
    if (a != b) {
      EXPECT_EQ(ab.normal, -ba.normal);
    } else {
      EXPECT_NEAR(ab.area, area_of(a), 1e-12 * area_of(a)) << trial;
    }
    // The force point lies in a (to round-off).
    for (size_t i = 0; i < a.size(); ++i) {
      const Vec2 e = a[(i + 1) % a.size()] - a[i];
      EXPECT_GE(cross(e, ab.centroid - a[i]), -1e-12 * norm(e)) << trial << " kind " << kind;
    }
  }
  EXPECT_GT(hits, 40000);
}

// -------------------------------------------------------------------------------------------
// Wall half-plane

bool wall(const Polygon& a, Vec2 point, Vec2 inward, Overlap& out) {
  return halfplane_overlap(a.data(), int(a.size()), point, inward, out);
}

TEST(HalfplaneOverlap, SquareHalfIntoWallGivesExactAreaCentroidAndChord) {
  // Wall y = 0.25 with the sample above (inward +y): the solid below takes y < 0.25.
  Overlap o;
  ASSERT_TRUE(wall(box(0, 0, 1, 1), {0.3, 0.25}, {0, 1}, o));
  EXPECT_EQ(o.area, 0.25);
  EXPECT_EQ(o.centroid, Vec2(0.5, 0.125));
  EXPECT_EQ(o.chord, 1.0);
  EXPECT_EQ(o.normal, Vec2(0, -1));

  // A side wall x = 0.75 with the sample to its left (inward -x).
  ASSERT_TRUE(wall(box(0, 0, 1, 1), {0.75, -5.0}, {-1, 0}, o));
  EXPECT_EQ(o.area, 0.25);
  EXPECT_EQ(o.centroid, Vec2(0.875, 0.5));
  EXPECT_EQ(o.chord, 1.0);
  EXPECT_EQ(o.normal, Vec2(1, 0));
}

TEST(HalfplaneOverlap, DiamondTipIntoWallGivesDepthSquared) {
  // A square turned 45 degrees, tip a depth delta into the floor: A = delta^2, chord = 2 delta.
  const double delta = 1e-3;
  Overlap o;
  ASSERT_TRUE(wall(diamond(1.0, {0.0, 1.0 - delta}), {5.0, 0.0}, {0, 1}, o));
  EXPECT_NEAR(o.area, delta * delta, 1e-12 * delta * delta);
  EXPECT_NEAR(o.chord, 2 * delta, 1e-12 * delta);
  EXPECT_NEAR(o.centroid.x, 0.0, 1e-15);
  EXPECT_NEAR(o.centroid.y, -delta / 3, 1e-15);
  EXPECT_NEAR(o.chord_midpoint.x, 0.0, 1e-15);
  EXPECT_NEAR(o.chord_midpoint.y, 0.0, 1e-15);  // on the wall line
  EXPECT_NEAR(o.normal_extent, delta, 1e-12 * delta);
}

TEST(HalfplaneOverlap, InclinedWallThroughCentreCutsSquareInHalf) {
  const double theta = kPi / 6;
  const Vec2 inward = {std::cos(theta), std::sin(theta)};
  Overlap o;
  ASSERT_TRUE(wall(box(0, 0, 1, 1), {0.5, 0.5}, inward, o));
  EXPECT_NEAR(o.area, 0.5, 1e-15);
  // The line through the centre along perp(inward) meets the top and bottom faces.
  EXPECT_NEAR(o.chord, 1 / std::cos(theta), 1e-15);
  EXPECT_LT(dot(o.centroid - Vec2(0.5, 0.5), inward), 0.0);
  EXPECT_EQ(o.normal, -inward);
}

TEST(HalfplaneOverlap, PolygonInFrontOfOrTouchingTheWallIsNoContact) {
  Overlap o;
  EXPECT_FALSE(wall(box(0, 0, 1, 1), {0, -0.5}, {0, 1}, o));
  EXPECT_FALSE(wall(box(0, 0, 1, 1), {0, 0}, {0, 1}, o));       // face on the wall
  EXPECT_FALSE(wall(diamond(1.0, {0, 1}), {0, 0}, {0, 1}, o));  // tip on the wall
  EXPECT_FALSE(wall(box(0, 0, 1, 1), {2, 0}, {-1, 0}, o));      // side wall
}

TEST(HalfplaneOverlap, PolygonWhollyBehindTheWallGivesItsWholeArea) {
  const Polygon square = box(0, 0, 1, 2);
  Overlap o;
  ASSERT_TRUE(wall(square, {0, 3}, {0, 1}, o));
  EXPECT_EQ(o.area, 2.0);
  EXPECT_EQ(o.centroid, Vec2(0.5, 1.0));
  EXPECT_EQ(o.normal, Vec2(0, -1));
  EXPECT_EQ(o.chord, 1.0) << "no crossing points: the extent along the wall";
  // A face exactly on the wall line, the rest behind: the chord is that face.
  ASSERT_TRUE(wall(square, {0, 2}, {0, 1}, o));
  EXPECT_EQ(o.area, 2.0);
  EXPECT_EQ(o.chord, 1.0);
}

}  // namespace
}  // namespace polydem

// Shapes made from a few numbers (core/shape.hpp): the second moments of area and elongation of
// an outline, and the irregular convex polygon of `shape NAME random`.
//
// Second moments about the origin of a counter-clockwise polygon, c_i = cross(p_i, p_{i+1}):
//   Ixx = int x^2 dA = 1/12 sum c_i (x_i^2 + x_i x_{i+1} + x_{i+1}^2)   (Iyy alike in y)
//   Ixy = int x y dA = 1/24 sum c_i (x_i y_{i+1} + 2 x_i y_i + 2 x_{i+1} y_{i+1} + x_{i+1} y_i)
// A shape's vertices are about its centroid, so these are the central moments.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/shape.hpp"
#include "util/constants.hpp"
#include "util/error.hpp"
#include "util/random.hpp"

namespace polydem {

namespace {

AreaMoments moments_about_origin(const std::vector<Vec2>& v) {
  AreaMoments m;
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = v[i];
    const Vec2 b = v[(i + 1) % n];
    const double c = a.x * b.y - b.x * a.y;
    m.xx += c * (a.x * a.x + a.x * b.x + b.x * b.x) / 12.0;
    m.yy += c * (a.y * a.y + a.y * b.y + b.y * b.y) / 12.0;
    m.xy += c * (a.x * b.y + 2.0 * a.x * a.y + 2.0 * b.x * b.y + b.x * a.y) / 24.0;
  }
  return m;
}

double polygon_area(const std::vector<Vec2>& v) {
  double twice = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i];
    const Vec2 b = v[(i + 1) % v.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return 0.5 * twice;
}

std::string number_text(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

void check_spec(const std::string& name, const RandomShapeSpec& spec) {
  const auto fail = [&](const std::string& what) { throw Error("shape " + name + ": " + what); };
  if (spec.vertices < kMinVertices || spec.vertices > kMaxVertices)
    fail("a random polygon needs " + std::to_string(kMinVertices) + " to " +
         std::to_string(kMaxVertices) + " vertices (got " + std::to_string(spec.vertices) + ")");
  if (!std::isfinite(spec.radius) || !(spec.radius > 0.0))
    fail("radius must be positive and finite (got " + number_text(spec.radius) + ")");
  if (!(spec.elongation >= 1.0 && spec.elongation <= kMaxAspect))
    fail("elongation must be in [1, " + number_text(kMaxAspect) + "] (got " +
         number_text(spec.elongation) + ")");
  // A triangle's largest arc, 2 pi (1 + A) / 3, must stay below pi for the corners to be convex.
  const double most = spec.vertices == 3 ? 0.45 : kMaxAngularity;
  if (!(spec.angularity >= 0.0 && spec.angularity <= most))
    fail("angularity must be in [0, " + number_text(most) + "]" +
         (spec.vertices == 3 ? " for a triangle" : "") + " (got " + number_text(spec.angularity) +
         ")");
}

}  // namespace

AreaMoments area_moments(const Shape& shape) { return moments_about_origin(shape.vertices); }

double shape_elongation(const Shape& shape) {
  const AreaMoments m = area_moments(shape);
  const double mean = 0.5 * (m.xx + m.yy);
  const double half_gap = std::hypot(0.5 * (m.xx - m.yy), m.xy);
  return std::sqrt((mean + half_gap) / (mean - half_gap));
}

Shape make_random_shape(const std::string& name, const RandomShapeSpec& spec) {
  check_spec(name, spec);
  const int n = spec.vertices;
  Random rng(spec.seed);
  // On the unit circle, in increasing angle: every arc between neighbours is below pi, so the
  // polygon is convex (and strictly, no arc being 0 or pi).
  const double spacing = 2.0 * kPi / n;
  const double phase = spacing * rng.uniform();
  std::vector<Vec2> p(n);
  for (int k = 0; k < n; ++k) {
    const double angle = phase + spacing * (k + spec.angularity * (rng.uniform() - 0.5));
    p[k] = {std::cos(angle), std::sin(angle)};
  }
  // About the centroid, then the linear map M^(-1/2) that makes the moment tensor M isotropic:
  // with M = [a b; b c], M^(1/2) = (M + sqrt(det M) I) / sqrt(a + c + 2 sqrt(det M)).
  const Shape base = make_shape(name, p);
  const AreaMoments m = area_moments(base);
  const double root_det = std::sqrt(m.xx * m.yy - m.xy * m.xy);
  const double t = std::sqrt(m.xx + m.yy + 2.0 * root_det);
  // The inverse of [a+s b; b c+s] / t is t [c+s -b; -b a+s] / ((a+s)(c+s) - b^2).
  const double det_root = ((m.xx + root_det) * (m.yy + root_det) - m.xy * m.xy) / t;
  std::vector<Vec2> v(n);
  for (int k = 0; k < n; ++k) {
    const Vec2 q = base.vertices[k];
    const Vec2 isotropic{((m.yy + root_det) * q.x - m.xy * q.y) / det_root,
                         (-m.xy * q.x + (m.xx + root_det) * q.y) / det_root};
    v[k] = {spec.elongation * isotropic.x, isotropic.y};
  }
  // The area of `regular N radius R aspect E`: E N R^2 sin(2 pi / N) / 2.
  const double target = spec.elongation * 0.5 * n * spec.radius * spec.radius * std::sin(spacing);
  const double scale = std::sqrt(target / polygon_area(v));
  return make_shape(name, v, scale);
}

}  // namespace polydem

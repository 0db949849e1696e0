// Shape construction: validation of the outline and its exact area properties.
//
// Formulas (polygon with vertices p_0..p_{n-1}, counter-clockwise, c_i = cross(p_i, p_{i+1})):
//   area                A = 1/2 sum c_i
//   centroid            C = 1/(6A) sum (p_i + p_{i+1}) c_i
//   polar moment about the origin
//                       J = 1/12 sum c_i (|p_i|^2 + p_i.p_{i+1} + |p_{i+1}|^2)
// (the last is Ix + Iy of the usual shoelace second moments). The vertices are first shifted to
// the first vertex for the centroid, then re-centred on the centroid and J is evaluated there,
// so no parallel-axis subtraction (J_origin - A |C|^2) loses digits.
#include "core/shape.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "util/constants.hpp"
#include "util/error.hpp"

namespace polydem {
namespace {

// Two vertices closer than this fraction of the outline's diameter are the same vertex; a turn
// with |sin(angle)| below it is a straight line.
constexpr double kRelativeTolerance = 1e-12;
// The range of a shape's coordinates (m); see check_counts_and_numbers.
constexpr double kMinShapeExtent = 1e-30;
constexpr double kMaxShapeExtent = 1e30;

std::string format_number(double value) {
  std::ostringstream text;
  text.precision(6);
  text << value;
  return text.str();
}

std::string format_point(Vec2 p) {
  return "(" + format_number(p.x) + ", " + format_number(p.y) + ")";
}

[[noreturn]] void fail(const std::string& name, const std::string& what) {
  throw Error("shape " + name + ": " + what);
}

// Vertices are numbered from 1 in messages, as in the deck.
std::string vertex_label(int index) { return std::to_string(index + 1); }

void check_counts_and_numbers(const std::string& name, const std::vector<Vec2>& input,
                              double scale) {
  if (!std::isfinite(scale) || scale <= 0.0) {
    fail(name, "scale must be positive and finite (got " + format_number(scale) + ")");
  }
  const int n = static_cast<int>(input.size());
  if (n < kMinVertices || n > kMaxVertices) {
    fail(name, std::to_string(n) + " vertices given; a polygon needs " +
                   std::to_string(kMinVertices) + " to " + std::to_string(kMaxVertices));
  }
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(input[i].x) || !std::isfinite(input[i].y)) {
      fail(name, "vertex " + vertex_label(i) + " is not a finite number " + format_point(input[i]));
    }
    if (!std::isfinite(input[i].x * scale) || !std::isfinite(input[i].y * scale)) {
      fail(name, "vertex " + vertex_label(i) + " overflows when multiplied by the scale");
    }
  }
  // Squares and fourth powers of the coordinates (area, polar moment, distances) must stay
  // normal numbers: outside this range they overflow or vanish, and every vertex would look
  // like the same point.
  double extent = 0.0;
  for (const Vec2& p : input)
    extent = std::max({extent, std::abs(p.x * scale), std::abs(p.y * scale)});
  if (extent > kMaxShapeExtent || (extent > 0.0 && extent < kMinShapeExtent)) {
    fail(name, "the vertices reach " + format_number(extent) +
                   " m from the origin (after scaling); polydem computes with shapes of " +
                   format_number(kMinShapeExtent) + " m to " + format_number(kMaxShapeExtent) +
                   " m");
  }
}

double diameter(const std::vector<Vec2>& v) {
  double largest2 = 0.0;
  for (size_t i = 0; i < v.size(); ++i) {
    for (size_t j = i + 1; j < v.size(); ++j) largest2 = std::max(largest2, norm2(v[j] - v[i]));
  }
  return std::sqrt(largest2);
}

void check_repeated(const std::string& name, const std::vector<Vec2>& v,
                    const std::vector<Vec2>& input, double size) {
  const double limit = kRelativeTolerance * size;
  for (size_t i = 0; i < v.size(); ++i) {
    for (size_t j = i + 1; j < v.size(); ++j) {
      if (norm(v[j] - v[i]) <= limit) {
        fail(name, "vertices " + vertex_label(int(i)) + " and " + vertex_label(int(j)) +
                       " are the same point " + format_point(input[i]));
      }
    }
  }
}

// All vertices within kRelativeTolerance * size of the line through the two farthest apart.
void check_all_collinear(const std::string& name, const std::vector<Vec2>& v, double size) {
  size_t first = 0, second = 1;
  double largest2 = -1.0;
  for (size_t i = 0; i < v.size(); ++i) {
    for (size_t j = i + 1; j < v.size(); ++j) {
      if (norm2(v[j] - v[i]) > largest2) {
        largest2 = norm2(v[j] - v[i]);
        first = i;
        second = j;
      }
    }
  }
  const Vec2 axis = (v[second] - v[first]) / size;
  for (const Vec2& p : v) {
    if (std::abs(cross(axis, p - v[first])) > kRelativeTolerance * size) return;
  }
  fail(name, "all vertices are collinear (zero area)");
}

// Checks that the outline turns the same way at every vertex and goes round exactly once.
// Returns +1 for counter-clockwise, -1 for clockwise input.
int check_convex(const std::string& name, const std::vector<Vec2>& v,
                 const std::vector<Vec2>& input) {
  const int n = static_cast<int>(v.size());
  std::vector<double> turn(n);  // cross(incoming edge, outgoing edge) at each vertex
  double turning_angle = 0.0;
  double signed_area2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2 before = v[(i + n - 1) % n], here = v[i], after = v[(i + 1) % n];
    const Vec2 incoming = here - before, outgoing = after - here;
    turn[i] = cross(incoming, outgoing);
    if (std::abs(turn[i]) <= kRelativeTolerance * norm(incoming) * norm(outgoing)) {
      fail(name, "vertices " + vertex_label((i + n - 1) % n) + ", " + vertex_label(i) + ", " +
                     vertex_label((i + 1) % n) + " are collinear (remove vertex " +
                     vertex_label(i) + ")");
    }
    turning_angle += std::atan2(turn[i], dot(incoming, outgoing));
    signed_area2 += cross(here - v[0], after - v[0]);
  }
  if (!(std::abs(signed_area2) > 0.0)) {
    // Turns both ways with no net area: a figure eight (bow tie).
    for (int i = 1; i < n; ++i) {
      if ((turn[i] > 0.0) != (turn[0] > 0.0)) fail(name, "outline crosses itself; not convex");
    }
    fail(name, "zero area");
  }
  const int orientation = signed_area2 > 0.0 ? 1 : -1;
  for (int i = 0; i < n; ++i) {
    if ((turn[i] > 0.0 ? 1 : -1) != orientation) {
      fail(name,
           "outline is not convex at vertex " + vertex_label(i) + " " + format_point(input[i]));
    }
  }
  // A convex outline turns by 2 pi in total; a star drawn with all turns one way (a pentagram)
  // turns by 4 pi or more.
  if (std::abs(turning_angle) > 3.0 * kPi) {
    fail(name, "outline crosses itself (it winds around more than once); not convex");
  }
  return orientation;
}

// Area, centroid (re-centring the vertices on it) and polar moment of a counter-clockwise
// outline; see the formulas at the top of the file.
void compute_area_properties(Shape& shape) {
  std::vector<Vec2>& v = shape.vertices;
  const int n = static_cast<int>(v.size());
  const Vec2 origin = v[0];
  double area2 = 0.0;
  Vec2 moment;  // sum (p_i + p_{i+1}) c_i, relative to `origin`
  for (int i = 0; i < n; ++i) {
    const Vec2 p = v[i] - origin, q = v[(i + 1) % n] - origin;
    const double c = cross(p, q);
    area2 += c;
    moment += (p + q) * c;
  }
  const Vec2 centroid = origin + moment / (3.0 * area2);
  for (Vec2& p : v) p -= centroid;

  double area2_centred = 0.0, polar12 = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2 p = v[i], q = v[(i + 1) % n];
    const double c = cross(p, q);
    area2_centred += c;
    polar12 += c * (dot(p, p) + dot(p, q) + dot(q, q));
  }
  shape.area = 0.5 * area2_centred;
  shape.polar_moment = polar12 / 12.0;
}

void compute_extents(Shape& shape) {
  const std::vector<Vec2>& v = shape.vertices;
  const int n = static_cast<int>(v.size());
  double radius2 = 0.0;
  for (const Vec2& p : v) radius2 = std::max(radius2, norm2(p));
  shape.radius = std::sqrt(radius2);
  // The smallest caliper width of a convex polygon is attained with one caliper on an edge
  // (rotating calipers), so it is min over edges of the farthest vertex from the edge's line.
  double min_width = INFINITY;
  for (int i = 0; i < n; ++i) {
    const Vec2 start = v[i], edge = v[(i + 1) % n] - v[i];
    const Vec2 direction = edge / norm(edge);
    double width = 0.0;
    for (const Vec2& p : v) width = std::max(width, cross(direction, p - start));
    min_width = std::min(min_width, width);
  }
  shape.min_width = min_width;
}

}  // namespace

Shape make_shape(const std::string& name, std::vector<Vec2> vertices, double scale,
                 std::vector<std::string>* warnings) {
  check_counts_and_numbers(name, vertices, scale);
  const std::vector<Vec2> input = vertices;  // as given, for messages
  for (Vec2& p : vertices) p *= scale;

  const double size = diameter(vertices);
  check_repeated(name, vertices, input, size);
  check_all_collinear(name, vertices, size);
  if (check_convex(name, vertices, input) < 0) {
    // Keep the first vertex first, reverse the rest.
    std::reverse(vertices.begin() + 1, vertices.end());
    if (warnings != nullptr) {
      warnings->push_back("shape " + name +
                          ": vertices were clockwise; reordered counter-clockwise");
    }
  }

  Shape shape;
  shape.name = name;
  shape.vertices = std::move(vertices);
  compute_area_properties(shape);
  compute_extents(shape);
  return shape;
}

double equivalent_diameter(const Shape& s) { return 2.0 * std::sqrt(s.area / kPi); }

Shape make_regular_shape(const std::string& name, int n, double radius, double aspect) {
  if (n < kMinVertices || n > kMaxVertices) {
    fail(name, "a regular polygon needs " + std::to_string(kMinVertices) + " to " +
                   std::to_string(kMaxVertices) + " vertices (got " + std::to_string(n) + ")");
  }
  if (!std::isfinite(radius) || radius <= 0.0) {
    fail(name, "radius must be positive and finite (got " + format_number(radius) + ")");
  }
  if (!(aspect >= 1.0 && aspect <= kMaxAspect)) {
    fail(name, "aspect must be in [1, " + format_number(kMaxAspect) + "] (got " +
                   format_number(aspect) + "; a shape elongated along y is one along x turned)");
  }
  std::vector<Vec2> vertices(n);
  for (int k = 0; k < n; ++k) {
    const double angle = 2.0 * kPi * k / n;
    vertices[k] = {aspect * radius * std::cos(angle), radius * std::sin(angle)};
  }
  Shape shape = make_shape(name, vertices);
  // The centroid of a regular polygon, stretched or not, is its centre exactly; keep the exact
  // vertices (first on the +x axis) instead of shifting them by the round-off of the computed
  // centroid. aspect * (radius cos) is radius cos itself for aspect 1: bit-identical.
  shape.vertices = vertices;
  compute_extents(shape);
  return shape;
}

}  // namespace polydem

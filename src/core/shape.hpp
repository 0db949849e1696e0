#pragma once
// Convex polygon shapes in their body frame. A shape is defined once (`shape NAME vertices ...`)
// and shared by every particle made from it; particles store only position and angle.
#include <string>
#include <vector>

#include "core/vec2.hpp"

namespace polydem {

constexpr int kMinVertices = 3;
constexpr int kMaxVertices = 16;

struct Shape {
  std::string name;
  // Counter-clockwise, re-centred so that the area centroid is the origin (body frame).
  std::vector<Vec2> vertices;
  double area = 0.0;          // m^2
  double polar_moment = 0.0;  // second polar moment of area about the centroid, m^4:
                              // the moment of inertia is density * thickness * polar_moment
  double radius = 0.0;        // bounding radius: max |vertex| (m)
  double min_width = 0.0;     // smallest width over all directions (m), for depth guards
};

// Builds a shape from vertices given in any order of orientation. Clockwise input is reversed
// and a warning appended to *warnings (if not null). Throws polydem::Error naming the shape for
// fewer than 3 or more than 16 vertices, repeated vertices, collinear vertices, zero area or a
// non-convex outline. `scale` multiplies every coordinate before anything else.
Shape make_shape(const std::string& name, std::vector<Vec2> vertices, double scale = 1.0,
                 std::vector<std::string>* warnings = nullptr);

// The diameter of the disk of the same area, 2 sqrt(A / pi) (m): a grain's size.
double equivalent_diameter(const Shape& s);

// Regular N-gon with circumradius R, first vertex on the +x axis, stretched along x by `aspect`
// (1 to kMaxAspect; an affine stretch keeps it convex, and its elongation, shape_elongation, is
// the aspect exactly; 1 is the regular polygon itself, bit for bit).
constexpr double kMaxAspect = 10.0;
Shape make_regular_shape(const std::string& name, int n, double radius, double aspect = 1.0);

// The central second moments of area of a shape's outline (m^4): integral of x^2, y^2 and x y
// over the polygon about its centroid.
struct AreaMoments {
  double xx = 0.0, yy = 0.0, xy = 0.0;
};
AreaMoments area_moments(const Shape& shape);
// Elongation sqrt(l1 / l2), l1 >= l2 the principal values of area_moments: 1 for any regular
// polygon (its tensor is isotropic), A for one stretched by A (the moments about the axes scale
// by A^3 and A).
double shape_elongation(const Shape& shape);

// An irregular convex polygon (`shape NAME random N radius R elongation E angularity A seed S`,
// core/shape_generators.cpp): N vertices on a circle, each moved from its regular angular place
// by up to A/2 of the spacing (uniform draws), made isotropic by the linear map that takes its
// second-moment tensor to a multiple of the identity, then stretched along x by E and scaled to
// the area of `regular N radius R aspect E`. Linear maps keep it convex; its elongation is E and
// its principal axis x exactly, its area that of the regular one; A sets how unequal its corners
// are (0: the regular polygon, turned). Deterministic: the same seed gives the same vertices.
struct RandomShapeSpec {
  int vertices = 6;
  double radius = 0.0;
  double elongation = 1.0;  // 1 to kMaxAspect
  double angularity = 0.0;  // 0 to kMaxAngularity (below 0.5 for triangles: convexity)
  unsigned long long seed = 1;
};
constexpr double kMaxAngularity = 0.9;
Shape make_random_shape(const std::string& name, const RandomShapeSpec& spec);

}  // namespace polydem

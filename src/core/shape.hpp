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

// Regular N-gon with circumradius R, first vertex on the +x axis.
Shape make_regular_shape(const std::string& name, int n, double radius);

}  // namespace polydem

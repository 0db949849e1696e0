#pragma once
// Clipping of convex polygons (Sutherland-Hodgman, the kernel of the contact geometry): the
// exact area a polygon has inside a convex region, and the parts of the boundaries that bound
// the intersection. The pore network (fluid/) computes void volumes, their rates of change and
// the pressure forces from these. Pure functions of world coordinates; no allocation; never NaN.
#include "core/shape.hpp"
#include "core/vec2.hpp"

namespace polydem {

// A convex clipping region has at most this many vertices (a triangle clipped by a triangle has
// at most 6; a box 4).
constexpr int kMaxClipperVertices = 8;

// The intersection of a convex polygon with a triangle, seen from both boundaries.
struct TriangleClip {
  double area = 0.0;  // m^2
  Vec2 centroid;
  // The polygon's own boundary inside the triangle, as segments boundary_from[k] ->
  // boundary_to[k] in the polygon's counter-clockwise direction (outward normal on the right).
  int boundary_count = 0;
  Vec2 boundary_from[kMaxVertices + 3];
  Vec2 boundary_to[kMaxVertices + 3];
  // The part of triangle edge e (from tri[e] to tri[(e + 1) % 3]) inside the polygon: the
  // parameters edge_from[e] <= edge_to[e] in [0, 1] along the edge (equal when it misses).
  double edge_from[3] = {0.0, 0.0, 0.0};
  double edge_to[3] = {0.0, 0.0, 0.0};
};

// Clips the convex counter-clockwise polygon (n vertices, 3 <= n <= kMaxVertices) to the
// counter-clockwise triangle tri. Returns false, leaving `out` untouched, when the intersection
// has no area above round-off (1e-14 of its squared extent), or for a degenerate triangle
// (zero or negative orientation). Works in coordinates relative to tri[0], so the round-off
// scales with the triangle, not with the distance from the world origin.
bool clip_polygon_to_triangle(const Vec2* polygon, int n, const Vec2 tri[3], TriangleClip& out);

// Area (and, if `centroid` is not null, centroid) of the intersection of the convex
// counter-clockwise polygon a (3 <= na <= kMaxVertices) with the convex counter-clockwise
// region b (3 <= nb <= kMaxClipperVertices). 0 when they do not overlap.
double convex_intersection_area(const Vec2* a, int na, const Vec2* b, int nb,
                                Vec2* centroid = nullptr);

// The intersection polygon itself: writes its vertices (counter-clockwise, at most
// na + nb <= kMaxVertices + kMaxClipperVertices) to `out` and returns their count (0 when
// empty).
int convex_intersection(const Vec2* a, int na, const Vec2* b, int nb, Vec2* out);

}  // namespace polydem

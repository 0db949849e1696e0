// Clipping of a convex polygon to a triangle or a convex region (core/clip.hpp).
//
// Algorithm: the polygon is clipped by the line of each edge of the region in turn
// (Sutherland-Hodgman, core/clip_kernel.hpp), in coordinates relative to the region's first
// vertex. Each edge of the result carries the tag of the line that made it (0: the polygon's
// own boundary), so one pass gives the area and centroid (shoelace), the pieces of the polygon's
// boundary inside the region (edges tagged 0) and the part of each region edge inside the
// polygon (the edge tagged with it; a convex intersection has at most one per line).
#include "core/clip.hpp"

#include "core/clip_kernel.hpp"

namespace polydem {
namespace {

using clip_kernel::ClipPolygon;
using clip_kernel::ClipResult;

// Loads the polygon relative to `origin`, every edge on its own boundary (tag 0).
void load(const Vec2* polygon, int n, Vec2 origin, ClipPolygon& out) {
  for (int i = 0; i < n; ++i) {
    out.x[i] = polygon[i].x - origin.x;
    out.y[i] = polygon[i].y - origin.y;
    out.on_clipper[i] = 0;
  }
  out.count = n;
}

// Clips `poly` by the lines of the nb region vertices (x, y) (local coordinates, a copy of the
// first after the last), tagging the edges of line e with e + 1. Returns the result (one of the
// two buffers) or null when empty.
const ClipPolygon* clip_by_region(ClipPolygon* buffers, const double* x, const double* y, int nb) {
  ClipPolygon* current = &buffers[0];
  ClipPolygon* next = &buffers[1];
  for (int e = 0; e < nb; ++e) {
    const ClipResult result =
        clip_kernel::clip_by_line(*current, *next, x[e], y[e], x[e + 1] - x[e], y[e + 1] - y[e],
                                  static_cast<unsigned char>(e + 1));
    if (result == ClipResult::kEmpty) return nullptr;
    if (result == ClipResult::kClipped) {
      ClipPolygon* swap = current;
      current = next;
      next = swap;
    }
  }
  return current;
}

// Parameter of local point (px, py) along the edge from (ax, ay) by (ex, ey): dot / |e|^2.
double along(double px, double py, double ax, double ay, double ex, double ey) {
  return ((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey);
}

}  // namespace

bool clip_polygon_to_triangle(const Vec2* polygon, int n, const Vec2 tri[3], TriangleClip& out) {
  if (n < kMinVertices || n > kMaxVertices) return false;
  const Vec2 origin = tri[0];
  const double x[4] = {0.0, tri[1].x - origin.x, tri[2].x - origin.x, 0.0};
  const double y[4] = {0.0, tri[1].y - origin.y, tri[2].y - origin.y, 0.0};
  if (!(x[1] * y[2] - x[2] * y[1] > 0.0)) return false;
  ClipPolygon buffers[2];
  load(polygon, n, origin, buffers[0]);
  const ClipPolygon* poly = clip_by_region(buffers, x, y, 3);
  if (poly == nullptr) return false;
  clip_kernel::AreaCentroid shape;
  if (!clip_kernel::area_and_centroid(*poly, shape)) return false;

  out.area = shape.area;
  out.centroid = origin + shape.centroid;
  out.boundary_count = 0;
  for (int e = 0; e < 3; ++e) out.edge_from[e] = out.edge_to[e] = 0.0;
  bool edge_seen[3] = {false, false, false};
  for (int i = 0; i < poly->count; ++i) {
    const int j = i + 1 == poly->count ? 0 : i + 1;
    const int tag = poly->on_clipper[i];
    if (tag == 0) {
      out.boundary_from[out.boundary_count] = origin + Vec2{poly->x[i], poly->y[i]};
      out.boundary_to[out.boundary_count] = origin + Vec2{poly->x[j], poly->y[j]};
      ++out.boundary_count;
      continue;
    }
    // An edge on triangle edge e = tag - 1; its ends' parameters, in order along the edge
    // (round-off could split one piece in two: keep their union).
    const int e = tag - 1;
    const double ex = x[e + 1] - x[e], ey = y[e + 1] - y[e];
    double s0 = along(poly->x[i], poly->y[i], x[e], y[e], ex, ey);
    double s1 = along(poly->x[j], poly->y[j], x[e], y[e], ex, ey);
    if (s1 < s0) {
      const double swap = s0;
      s0 = s1;
      s1 = swap;
    }
    s0 = clip_kernel::max_of(0.0, s0);
    s1 = clip_kernel::min_of(1.0, s1);
    if (!edge_seen[e]) {
      out.edge_from[e] = s0;
      out.edge_to[e] = s1;
      edge_seen[e] = true;
    } else {
      out.edge_from[e] = clip_kernel::min_of(out.edge_from[e], s0);
      out.edge_to[e] = clip_kernel::max_of(out.edge_to[e], s1);
    }
  }
  return true;
}

namespace {

// a clipped by the convex region b, in coordinates relative to b[0]; null when empty or below
// round-off. `shape` gets the local area and centroid.
const ClipPolygon* intersect(const Vec2* a, int na, const Vec2* b, int nb, ClipPolygon* buffers,
                             clip_kernel::AreaCentroid& shape) {
  if (na < kMinVertices || na > kMaxVertices || nb < 3 || nb > kMaxClipperVertices) return nullptr;
  double x[kMaxClipperVertices + 1], y[kMaxClipperVertices + 1];
  for (int k = 0; k < nb; ++k) {
    x[k] = b[k].x - b[0].x;
    y[k] = b[k].y - b[0].y;
  }
  x[nb] = x[0];
  y[nb] = y[0];
  load(a, na, b[0], buffers[0]);
  const ClipPolygon* poly = clip_by_region(buffers, x, y, nb);
  if (poly == nullptr || !clip_kernel::area_and_centroid(*poly, shape)) return nullptr;
  return poly;
}

}  // namespace

int convex_intersection(const Vec2* a, int na, const Vec2* b, int nb, Vec2* out) {
  ClipPolygon buffers[2];
  clip_kernel::AreaCentroid shape;
  const ClipPolygon* poly = intersect(a, na, b, nb, buffers, shape);
  if (poly == nullptr) return 0;
  for (int i = 0; i < poly->count; ++i) out[i] = b[0] + Vec2{poly->x[i], poly->y[i]};
  return poly->count;
}

double convex_intersection_area(const Vec2* a, int na, const Vec2* b, int nb, Vec2* centroid) {
  ClipPolygon buffers[2];
  clip_kernel::AreaCentroid shape;
  if (intersect(a, na, b, nb, buffers, shape) == nullptr) return 0.0;
  if (centroid != nullptr) *centroid = b[0] + shape.centroid;
  return shape.area;
}

}  // namespace polydem

// Separating edges of two convex polygons (core/separation.hpp).
//
// For the edge from u to w of a counter-clockwise polygon the interior is on the left:
// side(v) = cross(w - u, v - u) > 0 inside. The other polygon lies beyond the edge's line by more
// than a distance m when side(v) < -m |w - u| at each of its vertices; |w - u| <= L1 = |dx| + |dy|,
// so side(v) < -m L1 is enough and needs no square root.
#include "core/separation.hpp"

#include <cmath>

#include "core/shape.hpp"

namespace polydem {
namespace {

// The margin m of an edge starting at u with L1 length `length1`: 1e-9 of the edge plus 1e-12 of
// the coordinates, against polygon_overlap's round-off of about 1e-16 of either.
double margin(Vec2 u, double length1) {
  return 1e-9 * length1 + 1e-12 * (std::fabs(u.x) + std::fabs(u.y));
}

// True when every vertex of q lies beyond the line of the edge from u to w by the margin.
bool beyond_edge(Vec2 u, Vec2 w, const Vec2* q, int nq) {
  const double ex = w.x - u.x, ey = w.y - u.y;
  const double length1 = std::fabs(ex) + std::fabs(ey);
  const double limit = -margin(u, length1) * length1;
  for (int j = 0; j < nq; ++j) {
    if (!(ex * (q[j].y - u.y) - ey * (q[j].x - u.x) < limit)) return false;
  }
  return true;
}

// The least distance of q's vertices beyond the line of the edge from u to w (negative when some
// vertex is inside it).
double distance_beyond(Vec2 u, Vec2 w, const Vec2* q, int nq) {
  const double ex = w.x - u.x, ey = w.y - u.y;
  double highest = -INFINITY;
  for (int j = 0; j < nq; ++j) {
    const double side = ex * (q[j].y - u.y) - ey * (q[j].x - u.x);
    highest = side > highest ? side : highest;
  }
  return -highest / std::hypot(ex, ey);
}

bool valid(int n) { return n >= kMinVertices && n <= kMaxVertices; }

}  // namespace

bool separated_by(const Vec2* a, int na, const Vec2* b, int nb, SeparatingEdge edge) {
  if (edge == kNoSeparatingEdge || !valid(na) || !valid(nb)) return false;
  int e = edge - 1;
  if (e >= kMaxVertices) {  // an edge of b, a beyond it
    e -= kMaxVertices;
    if (e >= nb) return false;
    return beyond_edge(b[e], b[e + 1 == nb ? 0 : e + 1], a, na);
  }
  if (e >= na) return false;
  return beyond_edge(a[e], a[e + 1 == na ? 0 : e + 1], b, nb);
}

SeparatingEdge find_separating_edge(const Vec2* a, int na, const Vec2* b, int nb) {
  if (!valid(na) || !valid(nb)) return kNoSeparatingEdge;
  double best = 0.0;
  int best_code = kNoSeparatingEdge;
  for (int e = 0; e < na; ++e) {
    const double d = distance_beyond(a[e], a[e + 1 == na ? 0 : e + 1], b, nb);
    if (d > best) {
      best = d;
      best_code = 1 + e;
    }
  }
  for (int e = 0; e < nb; ++e) {
    const double d = distance_beyond(b[e], b[e + 1 == nb ? 0 : e + 1], a, na);
    if (d > best) {
      best = d;
      best_code = 1 + kMaxVertices + e;
    }
  }
  const SeparatingEdge code = static_cast<SeparatingEdge>(best_code);
  return separated_by(a, na, b, nb, code) ? code : kNoSeparatingEdge;
}

}  // namespace polydem

// Overlap of two convex polygons, and of a polygon with a wall half-plane.
//
// Algorithm (polygon_overlap):
//  1. Put the pair in a canonical order (lexicographic on the vertex lists) so that (a, b) and
//     (b, a) run the same arithmetic: swapping gives bit-identical area, centroid and chord and
//     exactly the opposite normal. Call the first polygon P (clipped) and the second Q (clipper).
//  2. Work in coordinates relative to P's first vertex, so round-off scales with the particle
//     size, not with the distance from the world origin.
//  3. Early rejection on one separating axis: the line between the vertex means. If P's support
//     along d = mean(Q) - mean(P) does not pass Q's, they are disjoint or touching.
//  4. Sutherland-Hodgman: clip P by the half-plane of each edge of Q that has an end below P's
//     support along d (the others cannot cut P: see overlap_in_order), starting with the edges
//     at Q's vertex nearest P (they cut most, and a disjoint pair usually empties there). For a
//     shallow contact that leaves two or three passes. Every vertex carries a flag telling
//     whether the overlap edge that starts there lies on Q's boundary (made by a clip line) or
//     on P's boundary.
//  5. Area and centroid by the shoelace formula about the first overlap vertex.
//  6. The crossing points are the vertices where the boundary switches between P and Q. The
//     chord vector D = sum over P-arcs of (arc end - arc start) is S2 - S1 for the usual single
//     arc (more arcs arise only from round-off; their sum is the net chord). P's outward normal
//     integrated over its arc is perp_right(D), so n = (D.y, -D.x) / |D| points out of P into Q:
//     the orientation comes from the topology of the overlap, not from a dot product with the
//     centre line that can vanish.
//  7. No arc (one polygon inside the other) or a chord at round-off level: the normal is along
//     mean(Q) - mean(P) (+x if the means coincide), the chord the overlap's extent across it.
#include "core/overlap.hpp"

#include <emmintrin.h>

#include <cmath>
#include <cstring>

#include "core/clip_kernel.hpp"
#include "core/shape.hpp"

namespace polydem {
namespace {

// A chord shorter than this fraction of the overlap's extent has no reliable direction.
constexpr double kChordNoise = 1e-14;

constexpr double kInverseCount[kMaxVertices + 1] = {
    0.0,     1.0,      1.0 / 2,  1.0 / 3,  1.0 / 4,  1.0 / 5,  1.0 / 6,  1.0 / 7, 1.0 / 8,
    1.0 / 9, 1.0 / 10, 1.0 / 11, 1.0 / 12, 1.0 / 13, 1.0 / 14, 1.0 / 15, 1.0 / 16};

// The Sutherland-Hodgman kernel (core/clip_kernel.hpp). Every clip line tags its edges 1: here
// on_clipper only tells the clipper's boundary (1) from P's own (0).
using clip_kernel::area_and_centroid;
using clip_kernel::AreaCentroid;
using clip_kernel::ClipPolygon;
using clip_kernel::ClipResult;
using clip_kernel::max_of;
using clip_kernel::min_of;
constexpr unsigned char kOnClipper = 1;

// Width of the polygon across `normal`: its extent along the tangent perp(normal).
double extent_across(const ClipPolygon& poly, Vec2 normal) {
  const Vec2 tangent = perp(normal);
  double low = INFINITY, high = -INFINITY;
  for (int i = 0; i < poly.count; ++i) {
    const double s = tangent.x * poly.x[i] + tangent.y * poly.y[i];
    low = min_of(low, s);
    high = max_of(high, s);
  }
  return high - low;
}

// The point of the energy law's force line nearest the crossing points' mean (local coordinates
// about `origin`, the result in world coordinates): with E that mean and q = sum over P-arcs of
// (|end|^2 - |start|^2) / 2, the line x . D = q runs along the normal and through (S1 + S2) / 2 for
// one arc. Deep overlaps can have several (convex outlines may cross 2k times): then the nearest
// point to E, so that the energy law's torque is exact for any count.
Vec2 chord_midpoint(const ClipPolygon& poly, Vec2 origin, double chord_x, double chord_y) {
  double ends_x = 0.0, ends_y = 0.0, moment = 0.0;
  int ends = 0;
  unsigned char before = poly.on_clipper[poly.count - 1];
  for (int i = 0; i < poly.count; ++i) {
    const unsigned char here = poly.on_clipper[i];
    if (before != here) {
      const double sign = here ? 1.0 : -1.0;
      ends_x += poly.x[i];
      ends_y += poly.y[i];
      moment += sign * 0.5 * (poly.x[i] * poly.x[i] + poly.y[i] * poly.y[i]);
      ++ends;
    }
    before = here;
  }
  const double chord2 = chord_x * chord_x + chord_y * chord_y;
  const Vec2 mean = Vec2{ends_x, ends_y} / static_cast<double>(ends);
  const double along = (moment - (mean.x * chord_x + mean.y * chord_y)) / chord2;
  return origin + mean + Vec2{chord_x, chord_y} * along;
}

Vec2 unit_or_x(Vec2 v) {
  const double length = std::hypot(v.x, v.y);  // hypot: no underflow for tiny v
  return length > 0.0 ? v / length : Vec2{1.0, 0.0};
}

// Lexicographic order on (vertex list, count): decides which polygon is clipped.
bool comes_before(const Vec2* a, int na, const Vec2* b, int nb) {
  const int n = na < nb ? na : nb;
  for (int i = 0; i < n; ++i) {
    if (a[i].x != b[i].x) return a[i].x < b[i].x;
    if (a[i].y != b[i].y) return a[i].y < b[i].y;
  }
  return na < nb;
}

// Steps 2-7 of the algorithm for the canonical order: P clipped by Q, normal from P to Q.
bool overlap_in_order(const Vec2* p, int np, const Vec2* q, int nq, Overlap& out, unsigned parts) {
  // Local coordinates about P's first vertex. The loops run on SSE2 pairs: (x, y) of one vertex,
  // or the same coordinate of two vertices; each lane does the scalar code's IEEE operations in
  // its order (the sums vertex by vertex), so the bits are those of the scalar loops.
  const Vec2 origin = p[0];
  const __m128d origin_xy = _mm_loadu_pd(&p[0].x);
  ClipPolygon buffers[2];
  ClipPolygon* current = &buffers[0];
  ClipPolygon* next = &buffers[1];
  std::memset(current->on_clipper, 0, kMaxVertices);  // constant size: one store, no call
  __m128d p_sum = _mm_setzero_pd();
  for (int i = 0; i < np; ++i) {
    const __m128d v = _mm_sub_pd(_mm_loadu_pd(&p[i].x), origin_xy);
    _mm_storel_pd(current->x + i, v);
    _mm_storeh_pd(current->y + i, v);
    p_sum = _mm_add_pd(p_sum, v);
  }
  current->x[np] = current->x[0];  // the wrap copy: the pairs below end on it for an odd count
  current->y[np] = current->y[0];
  current->count = np;
  double qx[kMaxVertices + 2], qy[kMaxVertices + 2];  // one more: edge k runs from k to k + 1
  __m128d q_sum = _mm_setzero_pd();
  for (int j = 0; j < nq; ++j) {
    const __m128d v = _mm_sub_pd(_mm_loadu_pd(&q[j].x), origin_xy);
    _mm_storel_pd(qx + j, v);
    _mm_storeh_pd(qy + j, v);
    q_sum = _mm_add_pd(q_sum, v);
  }
  qx[nq] = qx[0];
  qy[nq] = qy[0];
  // mean(Q) - mean(P). The same arithmetic for both means: exactly zero for identical pairs.
  const __m128d centre = _mm_sub_pd(_mm_mul_pd(q_sum, _mm_set1_pd(kInverseCount[nq])),
                                    _mm_mul_pd(p_sum, _mm_set1_pd(kInverseCount[np])));
  const Vec2 centre_line = {_mm_cvtsd_f64(centre), _mm_cvtsd_f64(_mm_unpackhi_pd(centre, centre))};
  const __m128d cx = _mm_set1_pd(centre_line.x), cy = _mm_set1_pd(centre_line.y);
  // P's support along the centre line: max_of over the vertices (the wrap copy repeats vertex 0).
  __m128d high = _mm_set1_pd(-INFINITY);
  for (int i = 0; i < np; i += 2) {
    const __m128d s = _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(current->x + i), cx),
                                 _mm_mul_pd(_mm_loadu_pd(current->y + i), cy));
    high = _mm_max_pd(s, high);  // s > high ? s : high, as max_of
  }
  const double p_high = max_of(_mm_cvtsd_f64(high), _mm_cvtsd_f64(_mm_unpackhi_pd(high, high)));
  // Q's projections: their least value, the first vertex that has it (Q's vertex farthest
  // towards P, as the scalar running minimum found it) and bit j of q_below: vertex j lies below
  // P's support along the centre line.
  const __m128d p_high2 = _mm_set1_pd(p_high);
  __m128d low = _mm_set1_pd(INFINITY);
  double q_side[kMaxVertices + 2];
  unsigned q_below = 0;
  for (int j = 0; j < nq; j += 2) {
    const __m128d s =
        _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(qx + j), cx), _mm_mul_pd(_mm_loadu_pd(qy + j), cy));
    _mm_storeu_pd(q_side + j, s);
    low = _mm_min_pd(s, low);
    q_below |= unsigned(_mm_movemask_pd(_mm_cmplt_pd(s, p_high2))) << j;
  }
  q_below &= (2u << (nq - 1)) - 1;  // not the wrap copy's bit
  const double q_low = min_of(_mm_cvtsd_f64(low), _mm_cvtsd_f64(_mm_unpackhi_pd(low, low)));
  int q_nearest = 0;
  while (q_nearest < nq && !(q_side[q_nearest] == q_low)) ++q_nearest;
  if (q_nearest == nq) q_nearest = 0;  // no finite least value (not for finite outlines)
  const bool means_differ = centre_line.x != 0.0 || centre_line.y != 0.0;
  if (means_differ && p_high <= q_low) return false;

  // P lies in the half-plane H = {x.d <= p_high} (d the centre line), and Q n H is the
  // intersection of H with the half-planes of those edges of Q that have an end inside H (the
  // edges of the convex polygon Q n H are pieces of these and a piece of the line bounding H).
  // So P n Q is P clipped by these edges only: usually the two or three at Q's vertex nearest P.
  // Equal means (d = 0) give no such half-plane: then every edge clips.
  const unsigned all = (2u << (nq - 1)) - 1;  // nq <= 16 bits
  unsigned edges = all;                       // bit k: clip by the edge from vertex k to k + 1
  if (means_differ) edges = (q_below | (q_below >> 1) | (q_below << (nq - 1))) & all;

  // Those edges in order, starting with the one that ends at q_nearest (it cuts most, and a
  // disjoint pair usually empties there).
  const int first = q_nearest == 0 ? nq - 1 : q_nearest - 1;
  edges = ((edges >> first) | (edges << (nq - first))) & all;  // bit b: edge first + b
  while (edges != 0) {
    int k = first + __builtin_ctz(edges);
    edges &= edges - 1;
    k = k >= nq ? k - nq : k;
    const double edge_x = qx[k + 1] - qx[k], edge_y = qy[k + 1] - qy[k];
    const ClipResult result =
        clip_kernel::clip_by_line(*current, *next, qx[k], qy[k], edge_x, edge_y, kOnClipper);
    if (result == ClipResult::kEmpty) return false;
    if (result == ClipResult::kClipped) {
      ClipPolygon* swap = current;
      current = next;
      next = swap;
    }
  }

  AreaCentroid shape;
  if (!area_and_centroid(*current, shape)) return false;

  // Chord vector D = sum over P-arcs of (end - start); see step 6 above.
  const ClipPolygon& poly = *current;
  double chord_x = 0.0, chord_y = 0.0;
  int clipper_edges = 0;
  unsigned char before = poly.on_clipper[poly.count - 1];
  for (int i = 0; i < poly.count; ++i) {
    const unsigned char here = poly.on_clipper[i];
    clipper_edges += here;
    if (before != here) {
      const double sign = here ? 1.0 : -1.0;  // P-arc ends here / starts here
      chord_x += sign * poly.x[i];
      chord_y += sign * poly.y[i];
    }
    before = here;
  }
  const double chord2 = chord_x * chord_x + chord_y * chord_y;
  const bool has_arcs = clipper_edges > 0 && clipper_edges < poly.count;
  out.centroid = origin + shape.centroid;
  out.chord_midpoint = out.centroid;
  if (has_arcs && chord2 > kChordNoise * kChordNoise * shape.extent2) {
    const double chord = std::sqrt(chord2);
    out.normal = {chord_y / chord, -chord_x / chord};
    out.chord = chord;
    if (parts & kChordMidpoint) out.chord_midpoint = chord_midpoint(poly, origin, chord_x, chord_y);
  } else {
    out.normal = unit_or_x(centre_line);
    out.chord = extent_across(poly, out.normal);
  }
  // Along perp(perp(n)) = -n.
  out.normal_extent = parts & kNormalExtent ? extent_across(poly, perp(out.normal)) : 0.0;
  out.area = shape.area;
  return true;
}

}  // namespace

bool polygon_overlap(const Vec2* a, int na, const Vec2* b, int nb, Overlap& out, unsigned parts) {
  if (na < kMinVertices || nb < kMinVertices || na > kMaxVertices || nb > kMaxVertices) {
    return false;
  }
  // overlap_in_order writes `out` only once it has found an overlap.
  if (comes_before(b, nb, a, na)) {
    if (!overlap_in_order(b, nb, a, na, out, parts)) return false;
    out.normal = -out.normal;
    return true;
  }
  return overlap_in_order(a, na, b, nb, out, parts);
}

// One Sutherland-Hodgman pass of `a` against the solid side of the wall line, in coordinates
// relative to a's first vertex. The single edge of the result on the wall line (flagged by the
// clip) runs between the two crossing points: its length is the chord. A polygon wholly behind
// the wall has no crossing points: then the chord is its extent along the wall, as for a polygon
// wholly inside another in polygon_overlap.
bool halfplane_overlap(const Vec2* a, int na, Vec2 point, Vec2 inward, Overlap& out) {
  if (na < kMinVertices || na > kMaxVertices) return false;
  // Most polygons near a wall do not reach it: reject those before copying anything.
  double deepest = -INFINITY;
  for (int i = 0; i < na; ++i) deepest = max_of(deepest, dot(point - a[i], inward));
  if (!(deepest > 0.0)) return false;

  const Vec2 origin = a[0];
  ClipPolygon input, clipped;
  std::memset(input.on_clipper, 0, kMaxVertices);
  for (int i = 0; i < na; ++i) {
    input.x[i] = a[i].x - origin.x;
    input.y[i] = a[i].y - origin.y;
  }
  input.count = na;
  // Solid side: dot(x - point, inward) < 0, i.e. left of the line directed along perp(inward)
  // (cross(perp(n), x - point) = -dot(n, x - point)).
  const Vec2 wall = point - origin;
  const ClipResult result =
      clip_kernel::clip_by_line(input, clipped, wall.x, wall.y, -inward.y, inward.x, kOnClipper);
  if (result == ClipResult::kEmpty) return false;
  const ClipPolygon& poly = result == ClipResult::kClipped ? clipped : input;

  AreaCentroid shape;
  if (!area_and_centroid(poly, shape)) return false;
  out.normal = -inward;
  out.chord = -1.0;
  out.area = shape.area;
  out.centroid = origin + shape.centroid;
  out.chord_midpoint = out.centroid;
  for (int i = 0; i < poly.count; ++i) {
    if (poly.on_clipper[i]) {
      const int j = i + 1 == poly.count ? 0 : i + 1;
      const double dx = poly.x[j] - poly.x[i], dy = poly.y[j] - poly.y[i];
      out.chord = std::sqrt(dx * dx + dy * dy);
      out.chord_midpoint = origin + Vec2{poly.x[i] + poly.x[j], poly.y[i] + poly.y[j]} * 0.5;
      break;
    }
  }
  if (out.chord < 0.0) out.chord = extent_across(poly, out.normal);
  out.normal_extent = deepest;
  return true;
}

}  // namespace polydem

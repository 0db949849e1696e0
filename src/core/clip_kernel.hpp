#pragma once
// The Sutherland-Hodgman kernel behind the contact geometry (core/overlap.cpp) and the clipping
// functions of core/clip.hpp: one pass of a convex polygon against a line, and the shoelace
// area and centroid of the result. Header-only and inline, so that polygon_overlap (the hot
// path of a step) compiles to the same code as when the kernel was private to it; callers
// outside core use core/clip.hpp.
#include <emmintrin.h>

#include <cmath>

#include "core/shape.hpp"

namespace polydem::clip_kernel {

// A clipped polygon has at most kMaxVertices + (number of clip lines) vertices, and a pass over
// m vertices returns at most 3m/2 (kept vertices plus two crossing points per outside run, with
// no more outside runs than kept vertices); more than kMaxClipInput can only come from round-off
// on degenerate input, and such a pass reports an empty result. One more slot for the wrap copy.
constexpr int kMaxClipInput = 32;
constexpr int kCapacity = 3 * kMaxClipInput / 2 + 2;

// An overlap whose doubled area is below this fraction of its squared extent is the round-off
// sliver of a touching contact (a few ulps thick): empty. A real intersection with that little
// area has a depth below 1e-14 of its size.
constexpr double kAreaNoise = 1e-14;

inline double min_of(double a, double b) { return b < a ? b : a; }
inline double max_of(double a, double b) { return b > a ? b : a; }

// The polygon being clipped, structure of arrays (no constructors: nothing is zeroed per call).
// on_clipper[i] tells where the edge from vertex i to vertex i+1 lies: 0 on the clipped
// polygon's own boundary, otherwise the tag of the clip line that made it (polygon_overlap uses
// 1 for every line; the triangle clip uses 1 + the triangle edge).
struct ClipPolygon {
  int count;
  double x[kCapacity];
  double y[kCapacity];
  unsigned char on_clipper[kCapacity];
};

enum class ClipResult { kUnchanged, kClipped, kEmpty };

// Keeps the part of `in` with side(x) = cross(edge, x - start) >= 0, i.e. left of the directed
// line (inside a counter-clockwise polygon). Crossing points are at
//   t = s_i / (s_i - s_j)  between vertices i (inside) and j (outside) or the reverse;
// s_i and s_j have opposite signs there, so |s_i - s_j| >= |s_i| and t lies in [0, 1] without a
// guard. A vertex exactly on the line is kept and never duplicated by a crossing point. Edges of
// the result along the line get on_clipper = tag.
// `in` is modified only in its slot `count` (a copy of vertex 0, so that no index wraps).
//
// The sides are computed two vertices at a time (SSE2: each lane the same IEEE operations as the
// scalar expression, so the same bits), the copy of vertex 0 after the last one included, which
// lets an odd count end on a whole pair (its side[m] is side[0]).
inline ClipResult clip_by_line(ClipPolygon& in, ClipPolygon& out, double start_x, double start_y,
                               double edge_x, double edge_y, unsigned char tag) {
  const int m = in.count;
  double side[kCapacity + 1];
  // A copy of vertex 0 after the last one, so that edge i always runs from i to i + 1.
  in.x[m] = in.x[0];
  in.y[m] = in.y[0];
  const __m128d ex = _mm_set1_pd(edge_x), ey = _mm_set1_pd(edge_y);
  const __m128d sx = _mm_set1_pd(start_x), sy = _mm_set1_pd(start_y);
  __m128d low = _mm_set1_pd(INFINITY), high = _mm_set1_pd(-INFINITY);
  for (int i = 0; i < m; i += 2) {  // vertices i and i + 1 <= m
    const __m128d x = _mm_loadu_pd(in.x + i), y = _mm_loadu_pd(in.y + i);
    const __m128d s =
        _mm_sub_pd(_mm_mul_pd(ex, _mm_sub_pd(y, sy)), _mm_mul_pd(ey, _mm_sub_pd(x, sx)));
    _mm_storeu_pd(side + i, s);
    low = _mm_min_pd(s, low);  // s < low ? s : low, as min_of: a NaN side is passed over
    high = _mm_max_pd(s, high);
  }
  const double lowest = min_of(_mm_cvtsd_f64(low), _mm_cvtsd_f64(_mm_unpackhi_pd(low, low)));
  const double highest = max_of(_mm_cvtsd_f64(high), _mm_cvtsd_f64(_mm_unpackhi_pd(high, high)));
  if (!(lowest < 0.0)) return ClipResult::kUnchanged;
  if (!(highest > 0.0) || m > kMaxClipInput) return ClipResult::kEmpty;
  side[m] = side[0];  // an even count ends before it

  int n = 0;
  for (int i = 0; i < m; ++i) {
    const int j = i + 1;
    const double si = side[i], sj = side[j];
    if (si >= 0.0) {
      out.x[n] = in.x[i];
      out.y[n] = in.y[i];
      out.on_clipper[n] = in.on_clipper[i];
      ++n;
      if (sj < 0.0) {  // leaving: the edge from here runs along the clip line
        if (si == 0.0) {
          out.on_clipper[n - 1] = tag;
        } else {
          const double t = si / (si - sj);
          out.x[n] = in.x[i] + t * (in.x[j] - in.x[i]);
          out.y[n] = in.y[i] + t * (in.y[j] - in.y[i]);
          out.on_clipper[n] = tag;
          ++n;
        }
      }
    } else if (sj > 0.0) {  // entering (sj == 0: vertex j itself is the entry point)
      const double t = si / (si - sj);
      out.x[n] = in.x[i] + t * (in.x[j] - in.x[i]);
      out.y[n] = in.y[i] + t * (in.y[j] - in.y[i]);
      out.on_clipper[n] = in.on_clipper[i];
      ++n;
    }
  }
  out.count = n;
  return n >= 3 ? ClipResult::kClipped : ClipResult::kEmpty;
}

struct AreaCentroid {
  double area;
  Vec2 centroid;
  double extent2;  // max squared distance of a vertex from the first one
};

// Shoelace about the first vertex q_0 (terms with q_0 vanish):
//   2A = sum_{i=1}^{n-2} c_i, c_i = cross(q_i, q_{i+1});  C = q_0 + sum (q_i + q_{i+1}) c_i / (6A).
// Returns false for a zero-area (round-off) polygon.
inline bool area_and_centroid(const ClipPolygon& poly, AreaCentroid& result) {
  const double x0 = poly.x[0], y0 = poly.y[0];
  double area2 = 0.0, moment_x = 0.0, moment_y = 0.0, extent2 = 0.0;
  double xi = poly.x[1] - x0, yi = poly.y[1] - y0;
  extent2 = xi * xi + yi * yi;
  for (int i = 2; i < poly.count; ++i) {
    const double xj = poly.x[i] - x0, yj = poly.y[i] - y0;
    const double c = xi * yj - xj * yi;
    area2 += c;
    moment_x += (xi + xj) * c;
    moment_y += (yi + yj) * c;
    extent2 = max_of(extent2, xj * xj + yj * yj);
    xi = xj;
    yi = yj;
  }
  if (!(area2 > kAreaNoise * extent2)) return false;
  const double inverse = 1.0 / (3.0 * area2);
  result.area = 0.5 * area2;
  result.centroid = {x0 + moment_x * inverse, y0 + moment_y * inverse};
  result.extent2 = extent2;
  return true;
}

}  // namespace polydem::clip_kernel

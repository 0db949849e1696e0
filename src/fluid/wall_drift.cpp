#include "fluid/wall_drift.hpp"

#include <algorithm>
#include <cmath>

#include "core/clip.hpp"
#include "core/overlap.hpp"

namespace polydem {
namespace {

// The box corners, counter-clockwise from bottom-left.
void box_polygon(const Walls& w, Vec2 out[4]) {
  out[0] = {w.position[kLeft], w.position[kBottom]};
  out[1] = {w.position[kRight], w.position[kBottom]};
  out[2] = {w.position[kRight], w.position[kTop]};
  out[3] = {w.position[kLeft], w.position[kTop]};
}

double polygon_area(const Vec2* v, int n) {
  double twice = 0.0;
  for (int k = 1; k + 1 < n; ++k) twice += cross(v[k] - v[0], v[k + 1] - v[0]);
  return 0.5 * twice;
}

// Area of the polygon inside the box: its own area minus its part beyond the one wall it
// crosses (a half-plane clip); the full clip by the box when it crosses two.
double area_inside(const Vec2* v, int n, double area, const Vec2 box[4]) {
  unsigned crossed = 0;
  for (int k = 0; k < n; ++k)
    crossed |= (v[k].x <= box[0].x) | (v[k].x >= box[2].x) << 1 | (v[k].y <= box[0].y) << 2 |
               (v[k].y >= box[2].y) << 3;
  if (crossed == 0) return area;
  if (crossed & (crossed - 1)) return convex_intersection_area(v, n, box, 4);
  const int side = __builtin_ctz(crossed);  // kLeft, kRight, kBottom, kTop
  const Vec2 point = side == kLeft     ? box[0]
                     : side == kRight  ? box[2]
                     : side == kBottom ? box[0]
                                       : box[2];
  Overlap beyond;
  if (!halfplane_overlap(v, n, point, Walls::inward_normal(side), beyond)) return area;
  return area - beyond.area;
}

double distance_to_segment(Vec2 x, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double length2 = norm2(ab);
  double s = length2 > 0.0 ? dot(x - a, ab) / length2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return norm(x - (a + s * ab));
}

int nearest_face_pore(const PoreMesh& mesh, const std::vector<Vec2>& x, Vec2 point) {
  int pore = 0;
  double best = INFINITY;
  for (const WallFace& f : mesh.wall_faces) {
    const double d = distance_to_segment(point, x[f.vertex[0]], x[f.vertex[1]]);
    if (d < best) {
      best = d;
      pore = f.pore;
    }
  }
  return pore;
}

}  // namespace

double segment_length_inside(const Vec2* polygon, int n, Vec2 a, Vec2 b) {
  // Cyrus-Beck: keep the part of a + s (b - a), s in [0, 1], left of every edge.
  double low = 0.0, high = 1.0;
  const Vec2 d = b - a;
  for (int k = 0; k < n; ++k) {
    const Vec2 p = polygon[k], q = polygon[(k + 1) % n];
    const Vec2 e = q - p;
    const double at_a = cross(e, a - p);  // >= 0 inside
    const double rate = cross(e, d);
    if (rate == 0.0) {
      if (at_a < 0.0) return 0.0;
      continue;
    }
    const double s = -at_a / rate;
    if (rate > 0.0)
      low = std::max(low, s);
    else
      high = std::min(high, s);
    if (!(low < high)) return 0.0;
  }
  return (high - low) * norm(d);
}

void WallDrift::reset(const PoreMesh& mesh, const std::vector<Vec2>& vertex_positions,
                      const VolumeGradient& gradient, const Particles& particles,
                      const Walls& walls, double t) {
  thickness = t;
  walls_at_reset = walls.position;
  grains.clear();
  corner_applied.fill(0.0);
  followed.assign(particles.size(), 0);
  const GradientColumns columns = gradient_columns(gradient, particles.size());
  Vec2 box[4];
  box_polygon(walls, box);
  const double margin = kReach * mesh.spacing;
  for (int index : particles.index_of_id()) {
    const std::size_t p = static_cast<std::size_t>(index);
    if (!walls.within_reach(particles.position[p], particles.radius[p] + margin)) continue;
    followed[p] = 1;
    Grain g;
    g.particle = index;
    g.pore = nearest_face_pore(mesh, vertex_positions, particles.position[p]);
    const Vec2* v = particles.outline(p);
    const int n = particles.vertex_count(p);
    g.area = polygon_area(v, n);
    g.inside = area_inside(v, n, g.area, box);
    // The rate form's first-order change of t * area inside: minus the column sum of G.
    for (int k = columns.begin[p]; k < columns.begin[p + 1]; ++k) {
      g.d_position -= gradient.d_position[columns.entry[k]] / t;
      g.d_angle -= gradient.d_angle[columns.entry[k]] / t;
    }
    // Moving a wall outwards by dw adds dw times the wall segment's length inside the grain.
    g.d_wall[kLeft] = -segment_length_inside(v, n, box[0], box[3]);
    g.d_wall[kRight] = segment_length_inside(v, n, box[1], box[2]);
    g.d_wall[kBottom] = -segment_length_inside(v, n, box[0], box[1]);
    g.d_wall[kTop] = segment_length_inside(v, n, box[3], box[2]);
    g.position = particles.position[p];
    g.angle = particles.angle[p];
    grains.push_back(g);
  }
  // The corner rectangles of the box: to a pore at each corner.
  const unsigned corner_walls[4] = {(1u << kLeft) | (1u << kBottom),
                                    (1u << kRight) | (1u << kBottom), (1u << kLeft) | (1u << kTop),
                                    (1u << kRight) | (1u << kTop)};
  for (int c = 0; c < 4; ++c) {
    corner_pore[c] = -1;
    for (std::size_t i = 0; i < mesh.pore_count() && corner_pore[c] < 0; ++i)
      for (int v : mesh.triangles[i])
        if (mesh.vertices[v].walls == corner_walls[c]) corner_pore[c] = static_cast<int>(i);
  }
}

bool WallDrift::correct(const Particles& particles, const Walls& walls,
                        std::vector<double>& volume) {
  Vec2 box[4];
  box_polygon(walls, box);
  std::array<double, kWallCount> dw{};
  for (int s = 0; s < kWallCount; ++s) dw[s] = walls.position[s] - walls_at_reset[s];
  for (Grain& g : grains) {
    const std::size_t p = static_cast<std::size_t>(g.particle);
    const double exact = area_inside(particles.outline(p), particles.vertex_count(p), g.area, box);
    double linear = g.inside + dot(g.d_position, particles.position[p] - g.position) +
                    g.d_angle * (particles.angle[p] - g.angle);
    for (int s = 0; s < kWallCount; ++s) linear += g.d_wall[s] * dw[s];
    const double correction = -thickness * (exact - linear);  // void = box - solid inside
    volume[static_cast<std::size_t>(g.pore)] += correction - g.applied;
    g.applied = correction;
  }
  // W H = (R - L)(T - B): the second-order terms, one per corner.
  const double term[4] = {dw[kLeft] * dw[kBottom], -dw[kRight] * dw[kBottom], -dw[kLeft] * dw[kTop],
                          dw[kRight] * dw[kTop]};
  for (int c = 0; c < 4; ++c) {
    if (corner_pore[c] < 0) continue;
    const double correction = thickness * term[c];
    volume[static_cast<std::size_t>(corner_pore[c])] += correction - corner_applied[c];
    corner_applied[c] = correction;
  }
  bool reached = false;
  for (std::size_t p = 0; p < particles.size(); ++p)
    reached |= !followed[p] && walls.within_reach(particles.position[p], particles.radius[p]);
  return reached;
}

void WallDrift::relabel_particles(const std::vector<int>& order) {
  std::vector<int> new_index(order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    new_index[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
  for (Grain& g : grains) g.particle = new_index[static_cast<std::size_t>(g.particle)];
  std::vector<char> moved(followed.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    moved[k] = followed[static_cast<std::size_t>(order[k])];
  followed.swap(moved);
}

}  // namespace polydem

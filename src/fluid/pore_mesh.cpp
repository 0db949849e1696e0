#include "fluid/pore_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>
#include <utility>

#include "fluid/triangulation.hpp"
#include "util/constants.hpp"
#include "util/error.hpp"

namespace polydem {
namespace {

// Wall-point code: distinct for every (side, segment count, index), negative (ids are > 0).
std::int64_t wall_key(int side, int segments, int index) {
  return -1 - ((static_cast<std::int64_t>(side) << 40) |
               (static_cast<std::int64_t>(segments) << 20) | static_cast<std::int64_t>(index));
}

// Segments along a wall of `length`: round(length / spacing), at least 1, or the previous count
// while it stays within 0.6 of length / spacing (hysteresis: no flip-flop at x.5).
int segment_count(double length, double spacing, int previous) {
  const double ideal = length / spacing;
  if (previous > 0 && std::fabs(ideal - previous) < 0.6) return previous;
  return std::max(1, static_cast<int>(std::lround(ideal)));
}

// The points of the bottom and top walls (corners included, at fractions k / n) and of the left
// and right walls (corners excluded).
void add_wall_points(const std::array<int, kWallCount>& segments, std::vector<MeshVertex>& out) {
  for (int side : {kBottom, kTop}) {
    const int n = segments[side];
    for (int k = 0; k <= n; ++k) {
      MeshVertex v;
      const double f = static_cast<double>(k) / n;
      v.wx[kLeft] = 1.0 - f;
      v.wx[kRight] = f;
      v.wy[side] = 1.0;
      v.walls = 1u << side;
      if (k == 0) v.walls |= 1u << kLeft;
      if (k == n) v.walls |= 1u << kRight;
      v.key = wall_key(side, n, k);
      out.push_back(v);
    }
  }
  for (int side : {kLeft, kRight}) {
    const int n = segments[side];
    for (int k = 1; k < n; ++k) {
      MeshVertex v;
      const double f = static_cast<double>(k) / n;
      v.wx[side] = 1.0;
      v.wy[kBottom] = 1.0 - f;
      v.wy[kTop] = f;
      v.walls = 1u << side;
      v.key = wall_key(side, n, k);
      out.push_back(v);
    }
  }
}

bool inside_with_margin(Vec2 x, const Walls& walls, double margin) {
  return x.x - walls.position[kLeft] >= margin && walls.position[kRight] - x.x >= margin &&
         x.y - walls.position[kBottom] >= margin && walls.position[kTop] - x.y >= margin;
}

bool same_vertices(const PoreMesh& a, const PoreMesh& b) {
  if (a.vertices.size() != b.vertices.size() || a.wall_segments != b.wall_segments) return false;
  for (std::size_t k = 0; k < a.vertices.size(); ++k)
    if (a.vertices[k].key != b.vertices[k].key) return false;
  return true;
}

// The vertex of triangle t that is neither a nor b.
int third_vertex(const std::array<int, 3>& t, int a, int b) {
  for (int v : t)
    if (v != a && v != b) return v;
  return t[0];
}

// Every interior edge clearly locally Delaunay: the vertex across it lies outside the
// circumcircle, by a margin of 1e-9 of the determinant's scale (a nearly cocircular pair of
// triangles counts as not Delaunay: the triangulation decides it).
bool locally_delaunay(const PoreMesh& mesh, const std::vector<Vec2>& x) {
  for (const Pipe& pipe : mesh.pipes) {
    const auto& t = mesh.triangles[static_cast<std::size_t>(pipe.pore[0])];
    const int d = third_vertex(mesh.triangles[static_cast<std::size_t>(pipe.pore[1])],
                               pipe.vertex[0], pipe.vertex[1]);
    const Vec2 o = x[d];
    const Vec2 a = x[t[0]] - o, b = x[t[1]] - o, c = x[t[2]] - o;
    const double na = norm2(a), nb = norm2(b), nc = norm2(c);
    const double in_circle = na * cross(b, c) - nb * cross(a, c) + nc * cross(a, b);
    const double scale = std::max({na, nb, nc});
    if (!(in_circle < -1e-9 * scale * scale)) return false;
  }
  return true;
}

}  // namespace

// Every edge, keyed by its sorted vertex pair, sorted; a pair seen twice is a pipe.
void connect_mesh(PoreMesh& mesh) {
  mesh.pipes.clear();
  mesh.wall_faces.clear();
  struct Edge {
    int low, high, pore, from, to;
  };
  std::vector<Edge> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), static_cast<int>(i), a, b});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return x.low != y.low ? x.low < y.low : x.high != y.high ? x.high < y.high : x.pore < y.pore;
  });
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const Edge& e = edges[k];
    if (k + 1 < edges.size() && edges[k + 1].low == e.low && edges[k + 1].high == e.high) {
      mesh.pipes.push_back({{e.pore, edges[k + 1].pore}, {e.low, e.high}});
      ++k;
      continue;
    }
    const unsigned common = mesh.vertices[e.from].walls & mesh.vertices[e.to].walls;
    for (int side = 0; side < kWallCount; ++side)
      if (common & (1u << side)) mesh.wall_faces.push_back({e.pore, side, {e.from, e.to}});
  }
  std::sort(mesh.pipes.begin(), mesh.pipes.end(), [](const Pipe& x, const Pipe& y) {
    return x.pore[0] != y.pore[0] ? x.pore[0] < y.pore[0] : x.pore[1] < y.pore[1];
  });
  std::sort(mesh.wall_faces.begin(), mesh.wall_faces.end(),
            [](const WallFace& x, const WallFace& y) {
              return x.pore != y.pore ? x.pore < y.pore : x.side < y.side;
            });
}

Vec2 vertex_position(const MeshVertex& v, const Particles& particles, const Walls& walls) {
  if (v.particle >= 0) return particles.position[static_cast<std::size_t>(v.particle)];
  Vec2 x;
  for (int s = 0; s < kWallCount; ++s) {
    x.x += v.wx[s] * walls.position[s];
    x.y += v.wy[s] * walls.position[s];
  }
  return x;
}

void vertex_positions(const PoreMesh& mesh, const Particles& particles, const Walls& walls,
                      std::vector<Vec2>& out) {
  out.resize(mesh.vertices.size());
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k)
    out[k] = vertex_position(mesh.vertices[k], particles, walls);
}

PoreMesh build_pore_mesh(const Particles& particles, const Walls& walls, double spacing,
                         const PoreMesh* previous) {
  if (!walls.active || !(walls.width() > 0.0) || !(walls.height() > 0.0))
    throw Error("the pore network needs the four walls of a box with positive width and height");
  if (!(spacing > 0.0)) throw Error("the pore network needs a wall-point spacing > 0");
  // Checked before any count is made (a count that overflows an int, or the 20 bits of a
  // wall-point key, would otherwise be possible).
  const double limit =
      std::min(static_cast<double>(kMaxWallSegments),
               std::max(static_cast<double>(kMinWallSegmentLimit),
                        kWallSegmentsPerParticle * static_cast<double>(particles.size())));
  const double longest = std::max(walls.width(), walls.height()) / spacing;
  if (!(longest <= limit)) {
    std::ostringstream os;
    os << "the pore network would need " << std::setprecision(3) << std::ceil(longest)
       << " points along a wall (walls " << walls.width() << " m by " << walls.height()
       << " m, one point per mean particle size of " << spacing << " m); it allows "
       << static_cast<long>(limit) << " for " << particles.size()
       << " particles: fill the box with grains (the cylinder method needs a packed sample)";
    throw Error(os.str());
  }
  PoreMesh mesh;
  mesh.spacing = spacing;
  for (int side = 0; side < kWallCount; ++side) {
    const int before = previous != nullptr ? previous->wall_segments[side] : 0;
    mesh.wall_segments[side] = segment_count(walls.length(side), spacing, before);
  }
  mesh.wall_segments[kTop] = mesh.wall_segments[kBottom];  // the corners are shared
  mesh.wall_segments[kRight] = mesh.wall_segments[kLeft];
  add_wall_points(mesh.wall_segments, mesh.vertices);

  // Centroids in id order, inside the walls by the margin.
  const std::vector<int> index_of_id = particles.index_of_id();
  const double margin = kWallMargin * spacing;
  for (int index : index_of_id) {
    const Vec2 x = particles.position[static_cast<std::size_t>(index)];
    if (!inside_with_margin(x, walls, margin)) continue;
    MeshVertex v;
    v.particle = index;
    v.key = particles.id[static_cast<std::size_t>(index)];
    mesh.vertices.push_back(v);
  }
  // Equal points (coincident centroids): keep the first.
  std::vector<Vec2> points;
  vertex_positions(mesh, particles, walls, points);
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const Vec2 pa = points[a], pb = points[b];
    return pa.x != pb.x ? pa.x < pb.x : pa.y != pb.y ? pa.y < pb.y : a < b;
  });
  std::vector<char> keep(points.size(), 1);
  for (std::size_t k = 1; k < order.size(); ++k)
    if (points[order[k]] == points[order[k - 1]]) keep[order[k]] = 0;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!keep[k]) continue;
    mesh.vertices[kept] = mesh.vertices[k];
    points[kept] = points[k];
    ++kept;
  }
  mesh.vertices.resize(kept);
  points.resize(kept);

  // The previous triangles, while they are still those of a Delaunay triangulation of the same
  // points: no triangulation, the same pores.
  if (previous != nullptr && same_vertices(*previous, mesh) &&
      locally_delaunay(*previous, points)) {
    mesh.triangles = previous->triangles;
    mesh.pipes = previous->pipes;
    mesh.wall_faces = previous->wall_faces;
    mesh.kept_triangles = true;
    return mesh;
  }

  mesh.triangles = delaunay_triangulation(points).triangles;
  connect_mesh(mesh);
  return mesh;
}

bool has_inverted_pore(const PoreMesh& mesh, const std::vector<Vec2>& positions) {
  bool inverted = false;
  for (const auto& t : mesh.triangles) inverted |= !(twice_signed_area(t, positions) > 0.0);
  return inverted;
}

TurnoverGuard turnover_guard(const PoreMesh& mesh, const std::vector<Vec2>& x) {
  const std::size_t nv = mesh.vertices.size();
  std::vector<double> allowance(nv, INFINITY);
  TurnoverGuard guard;
  const double watch = kTurnoverWatch * mesh.spacing;
  for (std::size_t i = 0; i < mesh.pore_count(); ++i) {
    const auto& t = mesh.triangles[i];
    const double twice_area = twice_signed_area(t, x);
    const double l[3] = {norm(x[t[1]] - x[t[2]]), norm(x[t[2]] - x[t[0]]),
                         norm(x[t[0]] - x[t[1]])};  // l[k]: the edge opposite vertex k
    const double s = l[0] + l[1] + l[2] - std::max({l[0], l[1], l[2]});
    // The cross product of differences of coordinates of size X is rounded by about
    // eps X s: an area within a few hundred times that (or 1e-12 s^2) is not bounded.
    double size = 0.0;
    for (int v : t) size = std::max({size, std::fabs(x[v].x), std::fabs(x[v].y)});
    const double rounding = 256.0 * std::numeric_limits<double>::epsilon() * size * s;
    const double d = twice_area > 1e-12 * s * s + rounding
                         ? 0.5 * twice_area / (s + std::sqrt(s * s + 4.0 * twice_area))
                         : 0.0;
    if (!(d >= watch)) {
      guard.watched.push_back(static_cast<int>(i));
      continue;
    }
    for (int v : t) allowance[static_cast<std::size_t>(v)] = std::min(allowance[v], d);
  }
  for (std::size_t k = 0; k < nv; ++k) {
    if (!std::isfinite(allowance[k])) continue;  // in watched triangles only
    const double a2 = allowance[k] * allowance[k];
    if (mesh.vertices[k].particle >= 0) {
      guard.particle.push_back(mesh.vertices[k].particle);
      guard.particle_start.push_back(x[k]);
      guard.particle_allowance2.push_back(a2);
    } else {
      guard.wall_vertex.push_back(static_cast<int>(k));
      guard.wall_start.push_back(x[k]);
      guard.wall_allowance2.push_back(a2);
    }
  }
  return guard;
}

bool may_have_turned_over(const TurnoverGuard& guard, const PoreMesh& mesh,
                          const Particles& particles, const Walls& walls) {
  bool moved = false;
  for (std::size_t k = 0; k < guard.particle.size(); ++k)
    moved |= !(norm2(particles.position[static_cast<std::size_t>(guard.particle[k])] -
                     guard.particle_start[k]) < guard.particle_allowance2[k]);
  for (std::size_t k = 0; k < guard.wall_vertex.size(); ++k) {
    const MeshVertex& v = mesh.vertices[static_cast<std::size_t>(guard.wall_vertex[k])];
    moved |= !(norm2(vertex_position(v, particles, walls) - guard.wall_start[k]) <
               guard.wall_allowance2[k]);
  }
  if (moved) return true;
  for (int i : guard.watched) {
    const auto& t = mesh.triangles[static_cast<std::size_t>(i)];
    const Vec2 a = vertex_position(mesh.vertices[t[0]], particles, walls);
    const Vec2 b = vertex_position(mesh.vertices[t[1]], particles, walls);
    const Vec2 c = vertex_position(mesh.vertices[t[2]], particles, walls);
    if (!(cross(b - a, c - a) > 0.0)) return true;
  }
  return false;
}

namespace {
std::vector<int> new_indices(const std::vector<int>& order) {
  std::vector<int> new_index(order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    new_index[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
  return new_index;
}
}  // namespace

void relabel_particles(PoreMesh& mesh, const std::vector<int>& order) {
  const std::vector<int> new_index = new_indices(order);
  for (MeshVertex& v : mesh.vertices)
    if (v.particle >= 0) v.particle = new_index[static_cast<std::size_t>(v.particle)];
}

void relabel_particles(TurnoverGuard& guard, const std::vector<int>& order) {
  const std::vector<int> new_index = new_indices(order);
  for (int& p : guard.particle) p = new_index[static_cast<std::size_t>(p)];
}

}  // namespace polydem

#include "fluid/pore_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "core/clip.hpp"
#include "fluid/particle_bins.hpp"
#include "util/constants.hpp"

namespace polydem {
namespace {

// One row of the gradient while it is assembled: the entries of the particles met so far.
struct RowBuilder {
  std::vector<int> particle;
  std::vector<Vec2> d_position;
  std::vector<double> d_angle;
  double d_wall[kWallCount];

  void clear() {
    particle.clear();
    d_position.clear();
    d_angle.clear();
    for (double& w : d_wall) w = 0.0;
  }
  void add(int p, Vec2 dx, double dtheta) {
    for (std::size_t k = 0; k < particle.size(); ++k)
      if (particle[k] == p) {
        d_position[k] += dx;
        d_angle[k] += dtheta;
        return;
      }
    particle.push_back(p);
    d_position.push_back(dx);
    d_angle.push_back(dtheta);
  }
  void flush(VolumeGradient& g) const {
    g.particle.insert(g.particle.end(), particle.begin(), particle.end());
    g.d_position.insert(g.d_position.end(), d_position.begin(), d_position.end());
    g.d_angle.insert(g.d_angle.end(), d_angle.begin(), d_angle.end());
    g.row_begin.push_back(static_cast<int>(g.particle.size()));
    for (int s = 0; s < kWallCount; ++s)
      if (d_wall[s] != 0.0) {
        g.wall_side.push_back(s);
        g.d_wall.push_back(d_wall[s]);
        g.wall_pore.push_back(static_cast<int>(g.wall_begin.size()) - 1);
      }
    g.wall_begin.push_back(static_cast<int>(g.wall_side.size()));
  }
};

// The solid of the polygons inside one triangle, and its share of each triangle edge:
// solid_a[e] = sum_P int_P (1 - s) ds, solid_b[e] = sum_P int_P s ds (s in [0, 1] along edge e).
struct TriangleSolid {
  double area = 0.0;
  double solid_a[3] = {0.0, 0.0, 0.0};
  double solid_b[3] = {0.0, 0.0, 0.0};
};

// Clips every polygon near the triangle; adds the particle-boundary terms of the gradient.
void clip_particles(const Vec2 tri[3], const Particles& particles, const ParticleBins& bins,
                    double thickness, TriangleSolid& solid, RowBuilder& row) {
  const Vec2 lo{std::min({tri[0].x, tri[1].x, tri[2].x}), std::min({tri[0].y, tri[1].y, tri[2].y})};
  const Vec2 hi{std::max({tri[0].x, tri[1].x, tri[2].x}), std::max({tri[0].y, tri[1].y, tri[2].y})};
  bins.for_each_near(lo, hi, [&](int p) {
    const std::size_t i = static_cast<std::size_t>(p);
    TriangleClip clip;
    if (!clip_polygon_to_triangle(particles.outline(i), particles.vertex_count(i), tri, clip))
      return;
    solid.area += clip.area;
    // Chord vector D and moment M of the boundary inside the triangle; for a segment a -> b,
    // (|b - c|^2 - |a - c|^2) / 2 = (b - a) . ((a + b) / 2 - c), without the cancellation.
    const Vec2 c = particles.position[i];
    Vec2 chord;
    double moment = 0.0;
    for (int k = 0; k < clip.boundary_count; ++k) {
      const Vec2 a = clip.boundary_from[k], b = clip.boundary_to[k];
      chord += b - a;
      moment += dot(b - a, 0.5 * (a + b) - c);
    }
    row.add(p, thickness * perp(chord), thickness * moment);
    for (int e = 0; e < 3; ++e) {
      const double s0 = clip.edge_from[e], s1 = clip.edge_to[e];
      const double half_squares = 0.5 * (s1 * s1 - s0 * s0);
      solid.solid_a[e] += (s1 - s0) - half_squares;
      solid.solid_b[e] += half_squares;
    }
  });
}

// The outward direction of the strip's side at wall point v of wall `side` (see the header): the
// wall's outward normal, and at a corner also the other wall's, so that the two corner strips
// meet on the diagonal and the strips cover everything beyond the walls.
Vec2 strip_direction(const MeshVertex& v, int side) {
  Vec2 d = -Walls::inward_normal(side);
  for (int s = 0; s < kWallCount; ++s)
    if (s != side && (v.walls & (1u << s))) d -= Walls::inward_normal(s);
  return d;
}

// Adds dV/dX of a wall point to the row through its wall coefficients.
void add_wall_point_term(const MeshVertex& v, Vec2 d, RowBuilder& row) {
  for (int s = 0; s < kWallCount; ++s) row.d_wall[s] += d.x * v.wx[s] + d.y * v.wy[s];
}

// The grains' parts beyond a pore's wall edge X_a -> X_b (counter-clockwise in the triangle):
// the strip [X_b, X_a, X_a + depth d_a, X_b + depth d_b], split into two triangles. Adds their
// area to the solid, the polygons' boundary beyond the wall to the particle terms, and the
// sweep of the strip's two sides (each moves with its wall point) to the wall points' terms;
// its base (the wall edge) and the diagonal are inside the pore's region and sweep nothing.
void clip_beyond_wall(const PoreMesh& mesh, const WallFace& face, const Vec2& xa, const Vec2& xb,
                      double depth, const Particles& particles, const ParticleBins& bins,
                      double thickness, TriangleSolid& solid, RowBuilder& row) {
  const MeshVertex& va = mesh.vertices[static_cast<std::size_t>(face.vertex[0])];
  const MeshVertex& vb = mesh.vertices[static_cast<std::size_t>(face.vertex[1])];
  const Vec2 xa_far = xa + depth * strip_direction(va, face.side);
  const Vec2 xb_far = xb + depth * strip_direction(vb, face.side);
  const Vec2 halves[2][3] = {{xb, xa, xa_far}, {xb, xa_far, xb_far}};
  double side_a = 0.0, side_b = 0.0;  // fractions of the sides at X_a and X_b inside polygons
  for (int h = 0; h < 2; ++h) {
    const Vec2* tri = halves[h];
    TriangleSolid part;
    clip_particles(tri, particles, bins, thickness, part, row);
    solid.area += part.area;
    if (h == 0)
      side_a = part.solid_a[1] + part.solid_b[1];  // X_a -> X_a_far
    else
      side_b = part.solid_a[2] + part.solid_b[2];  // X_b_far -> X_b
  }
  const Vec2 side_a_edge = xa_far - xa, side_b_edge = xb - xb_far;
  const Vec2 normal_a{side_a_edge.y, -side_a_edge.x}, normal_b{side_b_edge.y, -side_b_edge.x};
  add_wall_point_term(va, -thickness * side_a * normal_a, row);
  add_wall_point_term(vb, -thickness * side_b * normal_b, row);
}

// The void part of the edges sweeping as the vertices move (see the header).
void add_vertex_terms(const PoreMesh& mesh, const std::array<int, 3>& t, const Vec2 tri[3],
                      const TriangleSolid& solid, double thickness, RowBuilder& row) {
  Vec2 normal[3];  // N_e = rot_-90(X_{e+1} - X_e)
  for (int e = 0; e < 3; ++e) {
    const Vec2 edge = tri[(e + 1) % 3] - tri[e];
    normal[e] = {edge.y, -edge.x};
  }
  for (int k = 0; k < 3; ++k) {
    const int before = (k + 2) % 3;  // the edge ending at vertex k
    const Vec2 d = thickness * (normal[k] * (0.5 - solid.solid_a[k]) +
                                normal[before] * (0.5 - solid.solid_b[before]));
    const MeshVertex& v = mesh.vertices[static_cast<std::size_t>(t[k])];
    if (v.particle >= 0) {
      row.add(v.particle, d, 0.0);
    } else {
      for (int s = 0; s < kWallCount; ++s) row.d_wall[s] += d.x * v.wx[s] + d.y * v.wy[s];
    }
  }
}

}  // namespace

PoreGeometry compute_pore_geometry(const PoreMesh& mesh, const std::vector<Vec2>& vertex_positions,
                                   const Particles& particles, const Walls& walls,
                                   double thickness) {
  PoreGeometry out;
  const std::size_t pores = mesh.pore_count();
  out.triangle_area.resize(pores);
  out.void_volume.resize(pores);
  const Vec2 lo{walls.position[kLeft], walls.position[kBottom]};
  const Vec2 hi{walls.position[kRight], walls.position[kTop]};
  const ParticleBins bins(particles, lo, hi);
  VolumeGradient& g = out.gradient;
  g.particle.reserve(8 * pores);
  g.d_position.reserve(8 * pores);
  g.d_angle.reserve(8 * pores);
  RowBuilder row;
  // Beyond the walls a grain reaches at most its bounding diameter; the strips go twice as far.
  double largest_radius = 0.0;
  for (double r : particles.radius) largest_radius = std::max(largest_radius, r);
  const double depth = 4.0 * largest_radius;
  std::size_t face = 0;  // mesh.wall_faces is sorted by pore
  for (std::size_t i = 0; i < pores; ++i) {
    const auto& t = mesh.triangles[i];
    const Vec2 tri[3] = {vertex_positions[t[0]], vertex_positions[t[1]], vertex_positions[t[2]]};
    const double area = 0.5 * cross(tri[1] - tri[0], tri[2] - tri[0]);
    out.triangle_area[i] = area;
    row.clear();
    const std::size_t first_face = face;
    while (face < mesh.wall_faces.size() && mesh.wall_faces[face].pore == static_cast<int>(i))
      ++face;
    if (!(area > 0.0)) {  // turned over: no volume, no gradient (the caller remeshes)
      out.void_volume[i] = 0.0;
      row.flush(g);
      continue;
    }
    TriangleSolid solid;
    clip_particles(tri, particles, bins, thickness, solid, row);
    // A wall edge: the grains beyond it are the pore's solid too, so that its wetted outlines
    // close along the wall (see the header); the edge itself then sweeps no solid.
    for (std::size_t f = first_face; f < face && depth > 0.0; ++f) {
      const WallFace& wall_face = mesh.wall_faces[f];
      for (int e = 0; e < 3; ++e) {
        if (t[e] != wall_face.vertex[0] || t[(e + 1) % 3] != wall_face.vertex[1]) continue;
        solid.solid_a[e] = solid.solid_b[e] = 0.0;
        clip_beyond_wall(mesh, wall_face, tri[e], tri[(e + 1) % 3], depth, particles, bins,
                         thickness, solid, row);
      }
    }
    out.void_volume[i] = thickness * (area - solid.area);
    add_vertex_terms(mesh, t, tri, solid, thickness, row);
    row.flush(g);
  }
  return out;
}

GradientColumns gradient_columns(const VolumeGradient& g, std::size_t particles) {
  GradientColumns c;
  c.begin.assign(particles + 1, 0);
  for (int p : g.particle) ++c.begin[static_cast<std::size_t>(p) + 1];
  for (std::size_t p = 1; p <= particles; ++p) c.begin[p] += c.begin[p - 1];
  c.pore.resize(g.particle.size());
  c.entry.resize(g.particle.size());
  std::vector<int> fill(c.begin.begin(), c.begin.end() - 1);
  for (std::size_t i = 0; i < g.pore_count(); ++i)
    for (int k = g.row_begin[i]; k < g.row_begin[i + 1]; ++k) {
      const int slot = fill[static_cast<std::size_t>(g.particle[k])]++;
      c.pore[slot] = static_cast<int>(i);
      c.entry[slot] = k;
    }
  return c;
}

void index_wall_entries(VolumeGradient& g) {
  g.wall_pore.assign(g.wall_side.size(), 0);
  for (std::size_t i = 0; i + 1 < g.wall_begin.size(); ++i)
    for (int k = g.wall_begin[i]; k < g.wall_begin[i + 1]; ++k)
      g.wall_pore[static_cast<std::size_t>(k)] = static_cast<int>(i);
}

void relabel_particles(VolumeGradient& g, const std::vector<int>& order) {
  std::vector<int> new_index(order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    new_index[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
  for (int& p : g.particle) p = new_index[static_cast<std::size_t>(p)];
}

Vec2 pore_centre(const PoreMesh& mesh, const std::vector<Vec2>& vertex_positions,
                 std::size_t pore) {
  const auto& t = mesh.triangles[pore];
  return (vertex_positions[t[0]] + vertex_positions[t[1]] + vertex_positions[t[2]]) / 3.0;
}

double pipe_conductance(double diameter, double viscosity, double length, double thickness) {
  const double d2 = diameter * diameter;
  return kPi * d2 * d2 / (128.0 * viscosity * length) * (thickness / kPipeSpacingAlongThickness);
}

std::vector<double> pipe_lengths(const PoreMesh& mesh, const std::vector<Vec2>& vertex_positions) {
  std::vector<double> out(mesh.pipes.size());
  const double floor = kMinPipeLength * mesh.spacing;
  for (std::size_t k = 0; k < mesh.pipes.size(); ++k) {
    const Pipe& pipe = mesh.pipes[k];
    const Vec2 a = pore_centre(mesh, vertex_positions, static_cast<std::size_t>(pipe.pore[0]));
    const Vec2 b = pore_centre(mesh, vertex_positions, static_cast<std::size_t>(pipe.pore[1]));
    out[k] = std::max(norm(b - a), floor);
  }
  return out;
}

std::vector<double> wall_face_lengths(const PoreMesh& mesh,
                                      const std::vector<Vec2>& vertex_positions,
                                      const Walls& walls) {
  std::vector<double> out(mesh.wall_faces.size());
  const double floor = kMinPipeLength * mesh.spacing;
  for (std::size_t k = 0; k < mesh.wall_faces.size(); ++k) {
    const WallFace& face = mesh.wall_faces[k];
    const Vec2 c = pore_centre(mesh, vertex_positions, static_cast<std::size_t>(face.pore));
    const double distance =
        std::fabs(dot(c - walls.point(face.side), Walls::inward_normal(face.side)));
    out[k] = std::max(distance, floor);
  }
  return out;
}

}  // namespace polydem

#pragma once
// The pores of the cylinder method (manual/physics.md, Pores): the triangles of a Delaunay
// triangulation of the particle centroids plus points along the four walls. The corners and
// points about one mean particle size apart on each wall make the triangulation's hull the
// inside of the walls, so that every bit of void inside the walls belongs to exactly one pore.
//
// Mesh vertices follow what they stand for: a particle's centroid, or a wall point whose position
// is a fixed linear combination of the wall positions (a point on the bottom wall at fraction f
// of its length is (x_left + f (x_right - x_left), y_bottom)), so the mesh stretches with the box.
// A centroid closer than kWallMargin * spacing to a wall line (a particle pushed into or through
// a wall) and a centroid equal to an earlier point are left out of the mesh: its polygon still
// takes solid area from the pores it covers (fluid/pore_geometry.hpp), it just is no vertex.
//
// Pipes join the two pores of each interior edge; wall faces are the pore edges on a wall line
// (where a drained wall's reservoir connects). Everything is in an order that depends on the
// particle ids and positions alone, not on the storage order of the particles.
#include <array>
#include <cstdint>
#include <vector>

#include "boundary/walls.hpp"
#include "core/particles.hpp"

namespace polydem {

// A centroid nearer a wall line than this fraction of the wall-point spacing is no mesh vertex.
constexpr double kWallMargin = 0.1;

// Most wall segments (per wall side) a mesh may have: kWallSegmentsPerParticle times the
// particle count, at least kMinWallSegmentLimit, at most kMaxWallSegments (the 20 bits of a
// wall point's key). A packed box of N grains has about sqrt(N) grain sizes along a wall, and
// at most about N (a single file of grains); walls far longer than that (an almost empty box)
// would make a mesh of mostly water, whose pores, long fans from the few grains to the walls,
// cost far more per step than the grains, and build_pore_mesh refuses them with an error.
constexpr int kMinWallSegmentLimit = 32;
constexpr int kWallSegmentsPerParticle = 2;
constexpr int kMaxWallSegments = (1 << 20) - 1;

struct MeshVertex {
  int particle = -1;  // storage index of the particle (its centroid), or -1 for a wall point
  // Wall point position: x = sum_s wx[s] * walls.position[s], y = sum_s wy[s] * position[s].
  std::array<double, kWallCount> wx{};
  std::array<double, kWallCount> wy{};
  unsigned walls = 0;  // bit s: the point lies on wall s (a corner on two)
  // Identity across remeshes: the particle id (> 0), or a negative code for a wall point.
  std::int64_t key = 0;
};

struct Pipe {
  int pore[2];    // the two pores, pore[0] < pore[1]
  int vertex[2];  // the shared edge's mesh vertices
};

struct WallFace {
  int pore;
  int side;       // WallSide
  int vertex[2];  // the edge's mesh vertices
};

struct PoreMesh {
  std::vector<MeshVertex> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise vertex indices: one per pore
  std::vector<Pipe> pipes;                    // sorted by (pore[0], pore[1])
  std::vector<WallFace> wall_faces;           // sorted by (pore, side)
  // Segments per wall (bottom/top: along x; left/right: along y), kept at the next remesh while
  // the wall length allows, so that the wall points stay the same points.
  std::array<int, kWallCount> wall_segments{};
  double spacing = 0.0;  // target distance between wall points (m)
  // Built from `previous` without a triangulation: the same points, and its triangles still
  // Delaunay (every interior edge clearly so), so the same pores.
  bool kept_triangles = false;

  std::size_t pore_count() const { return triangles.size(); }
};

// A new mesh at the current positions. `previous` (may be null) lends its wall segment counts
// when they stay within 0.6 segment of the walls' length / spacing, and its triangles when they
// are still a Delaunay triangulation of the same points (kept_triangles). Throws polydem::Error
// for walls that are not active or have no positive width and height, for a spacing <= 0, and
// for walls longer than the segment limit above allows.
PoreMesh build_pore_mesh(const Particles& particles, const Walls& walls, double spacing,
                         const PoreMesh* previous = nullptr);

// Pipes (interior edges) and wall faces (hull edges on a wall line) from mesh.triangles.
void connect_mesh(PoreMesh& mesh);

Vec2 vertex_position(const MeshVertex& v, const Particles& particles, const Walls& walls);

// Current positions of all mesh vertices (resized to the vertex count).
void vertex_positions(const PoreMesh& mesh, const Particles& particles, const Walls& walls,
                      std::vector<Vec2>& out);

// Twice the signed area of triangle t at the given vertex positions.
inline double twice_signed_area(const std::array<int, 3>& t, const std::vector<Vec2>& x) {
  return cross(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]]);
}

// True when a pore has turned over (zero or negative orientation): the mesh no longer tiles
// the box and must be rebuilt before its volumes mean anything. Costs one cross product a pore.
bool has_inverted_pore(const PoreMesh& mesh, const std::vector<Vec2>& positions);

// The cheap test of every step that no pore can have turned over, so that has_inverted_pore
// runs only when one might have. Three vertices each moved by less than d leave twice the
// signed area T = cross(b - a, c - a) of a triangle at least
//   T - 2 d (|b - a| + |c - a|) - 4 d^2
// (each edge vector changes by at most 2 d). With a the vertex opposite the longest edge and
// s = |b - a| + |c - a|, the root of that bound is d* = T / (s + sqrt(s^2 + 4 T)); a triangle's
// allowance is d*/2, which keeps at least T/2; T itself must be well above the rounding of the
// cross product (1e-12 s^2 and 256 eps X s, X the largest coordinate), or the triangle gets none.
// Each vertex gets the smallest allowance of its triangles. Triangles whose allowance is below
// kTurnoverWatch * spacing (slivers, which would make their vertices' allowance too small to
// last a few steps) are not in the vertices' allowances: they are checked exactly every step.
// So `may_have_turned_over` is false only when no triangle can have zero or negative area: the
// decision to remesh is the same as with has_inverted_pore every step.
inline constexpr double kTurnoverWatch = 0.01;

struct TurnoverGuard {
  // Particle vertices (storage index), their positions when the guard was set, allowance^2.
  std::vector<int> particle;
  std::vector<Vec2> particle_start;
  std::vector<double> particle_allowance2;
  // Wall points (mesh vertex index), likewise.
  std::vector<int> wall_vertex;
  std::vector<Vec2> wall_start;
  std::vector<double> wall_allowance2;
  // Triangles checked exactly every step.
  std::vector<int> watched;
};

// The guard of `mesh` at vertex positions x (all its triangles positively oriented or not).
TurnoverGuard turnover_guard(const PoreMesh& mesh, const std::vector<Vec2>& x);

// False when every vertex has moved by less than its allowance and every watched triangle is
// positively oriented: then has_inverted_pore is false too. True when one of them does not
// hold (a pore may have turned over: check with has_inverted_pore).
bool may_have_turned_over(const TurnoverGuard& guard, const PoreMesh& mesh,
                          const Particles& particles, const Walls& walls);

// After Particles::permute(order) (the particle at old index order[k] moved to index k).
void relabel_particles(PoreMesh& mesh, const std::vector<int>& order);
void relabel_particles(TurnoverGuard& guard, const std::vector<int>& order);

}  // namespace polydem

#pragma once
// Delaunay triangulation of points in the plane: the pores of the cylinder method are the
// triangles of the particle centroids plus points along the walls (manual/physics.md, Pores). This
// is the only file of polydem that includes CGAL (slow to compile).
#include <array>
#include <vector>

#include "core/vec2.hpp"

namespace polydem {

struct Triangulation {
  // Counter-clockwise vertex indices into the input points, one entry per triangle, sorted so
  // that the result depends on the point set alone (not on CGAL's insertion order).
  std::vector<std::array<int, 3>> triangles;
};

// Throws polydem::Error for fewer than three points or repeated points.
Triangulation delaunay_triangulation(const std::vector<Vec2>& points);

}  // namespace polydem

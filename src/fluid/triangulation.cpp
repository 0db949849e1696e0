#include "fluid/triangulation.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <utility>

#include "util/error.hpp"

namespace polydem {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using DataStructure =
    CGAL::Triangulation_data_structure_2<VertexBase, CGAL::Triangulation_face_base_2<Kernel>>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, DataStructure>;
}  // namespace

Triangulation delaunay_triangulation(const std::vector<Vec2>& points) {
  if (points.size() < 3) throw Error("a triangulation needs at least three points");
  std::vector<std::pair<Kernel::Point_2, int>> input;
  input.reserve(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    input.emplace_back(Kernel::Point_2(points[k].x, points[k].y), static_cast<int>(k));
  // Exact predicates: the triangulation is the same on every machine for the same points.
  Delaunay dt(input.begin(), input.end());
  if (dt.number_of_vertices() != points.size())
    throw Error("repeated points in the triangulation input");
  Triangulation result;
  result.triangles.reserve(dt.number_of_faces());
  for (auto face = dt.finite_faces_begin(); face != dt.finite_faces_end(); ++face) {
    std::array<int, 3> t{face->vertex(0)->info(), face->vertex(1)->info(), face->vertex(2)->info()};
    // Rotate so the smallest index comes first (orientation kept: CGAL faces are CCW).
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    result.triangles.push_back(t);
  }
  std::sort(result.triangles.begin(), result.triangles.end());
  return result;
}

}  // namespace polydem

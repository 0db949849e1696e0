#include "core/particles.hpp"

#include <cmath>

namespace polydem {

std::size_t Particles::add(const Shape& s, int shape_index, int material_index, double density,
                           double thickness, Vec2 pos, double angle_rad) {
  const std::size_t i = size();
  shape.push_back(shape_index);
  material.push_back(material_index);
  mass.push_back(density * s.area * thickness);
  inertia.push_back(density * s.polar_moment * thickness);
  radius.push_back(s.radius);
  position.push_back(pos);
  angle.push_back(angle_rad);
  velocity.emplace_back();
  omega.push_back(0.0);
  force.emplace_back();
  torque.push_back(0.0);
  world_vertices.resize(world_vertices.size() + s.vertices.size());
  vertex_begin.push_back(static_cast<int>(world_vertices.size()));
  update_outline(i, s);
  return i;
}

void Particles::update_outline(std::size_t i, const Shape& s) {
  const double c = std::cos(angle[i]);
  const double sn = std::sin(angle[i]);
  const Vec2 x = position[i];
  Vec2* out = world_vertices.data() + vertex_begin[i];
  const int n = static_cast<int>(s.vertices.size());
  for (int k = 0; k < n; ++k) out[k] = x + rotate(s.vertices[k], c, sn);
}

void Particles::clear() { *this = Particles{}; }

}  // namespace polydem

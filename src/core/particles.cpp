#include "core/particles.hpp"

#include <algorithm>
#include <cmath>

namespace polydem {

std::size_t Particles::add(const Shape& s, int shape_index, int material_index, double density,
                           double thickness, Vec2 pos, double angle_rad) {
  const std::size_t i = size();
  id.push_back(static_cast<int>(i) + 1);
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

std::vector<int> Particles::index_of_id() const {
  std::vector<int> index(size());
  for (std::size_t i = 0; i < size(); ++i)
    index[static_cast<std::size_t>(id[i] - 1)] = static_cast<int>(i);
  return index;
}

namespace {
template <class T>
void reorder(std::vector<T>& values, const std::vector<int>& order) {
  std::vector<T> out(values.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    out[k] = values[static_cast<std::size_t>(order[k])];
  values.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<int>& order) {
  std::vector<int> begin(vertex_begin.size());
  std::vector<Vec2> vertices(world_vertices.size());
  begin[0] = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t from = static_cast<std::size_t>(order[k]);
    const int count = vertex_count(from);
    std::copy(world_vertices.begin() + vertex_begin[from],
              world_vertices.begin() + vertex_begin[from] + count, vertices.begin() + begin[k]);
    begin[k + 1] = begin[k] + count;
  }
  vertex_begin.swap(begin);
  world_vertices.swap(vertices);
  reorder(id, order);
  reorder(shape, order);
  reorder(material, order);
  reorder(mass, order);
  reorder(inertia, order);
  reorder(radius, order);
  reorder(position, order);
  reorder(angle, order);
  reorder(velocity, order);
  reorder(omega, order);
  reorder(force, order);
  reorder(torque, order);
}

double mean_particle_size(const Particles& particles, const std::vector<Shape>& shapes) {
  if (particles.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    sum += equivalent_diameter(shapes[particles.shape[i]]);
  return sum / static_cast<double>(particles.size());
}

void Particles::clear() { *this = Particles{}; }

}  // namespace polydem

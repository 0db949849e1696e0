#pragma once
// Particle state, structure of arrays. Index i is the storage order; id[i] is the particle's
// number as the user sees it (1, 2, ... in order of creation), which never changes. The
// storage order changes only when Simulation::sort_particles puts neighbours next to each other
// in memory (at fixed steps, a function of the state alone), and it is saved in restarts: every
// sum over particles or contacts has an order that depends on the state alone, so results are
// the same for any thread count and across restarts.
#include <cstddef>
#include <vector>

#include "core/shape.hpp"
#include "core/vec2.hpp"

namespace polydem {

struct Particles {
  // Definition.
  std::vector<int> id;          // 1-based, unique, kept through sorts
  std::vector<int> shape;       // index into the simulation's shapes
  std::vector<int> material;    // index into the simulation's materials
  std::vector<double> mass;     // kg (density * area * thickness)
  std::vector<double> inertia;  // kg m^2 about the centroid
  std::vector<double> radius;   // bounding radius (m)

  // Kinematics, forces.
  std::vector<Vec2> position;  // centroid (m)
  std::vector<double> angle;   // rad, counter-clockwise
  std::vector<Vec2> velocity;
  std::vector<double> omega;   // rad/s
  std::vector<Vec2> force;     // N, total of the last force evaluation (before damping)
  std::vector<double> torque;  // N m

  // World-frame outline of particle i: world_vertices[vertex_begin[i] .. vertex_begin[i+1]).
  std::vector<int> vertex_begin{0};
  std::vector<Vec2> world_vertices;

  std::size_t size() const { return position.size(); }
  bool empty() const { return position.empty(); }
  int vertex_count(std::size_t i) const { return vertex_begin[i + 1] - vertex_begin[i]; }
  const Vec2* outline(std::size_t i) const { return world_vertices.data() + vertex_begin[i]; }

  // index_of_id()[id - 1] is the storage index of particle `id` (ids are 1 to size()).
  std::vector<int> index_of_id() const;

  // Appends a particle at rest, with id size() + 1; returns its index.
  std::size_t add(const Shape& s, int shape_index, int material_index, double density,
                  double thickness, Vec2 pos, double angle_rad);

  // Recomputes the world outline of particle i from its shape, position and angle.
  void update_outline(std::size_t i, const Shape& s);

  // Storage reorder: the particle at index order[k] moves to index k (order is a permutation).
  void permute(const std::vector<int>& order);

  void clear();
};

// The mean particle size d (m): the equivalent_diameter of each particle's shape, averaged over
// the particles; 0 without particles. The laboratory's d (servo, inertial number) and the pore
// mesh's spacing.
double mean_particle_size(const Particles& particles, const std::vector<Shape>& shapes);

}  // namespace polydem

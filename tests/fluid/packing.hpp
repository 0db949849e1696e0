#pragma once
// Scenes for the pore-network tests, built on core and boundary alone (no Simulation): the
// study's polygons, hand-made arrangements, random non-overlapping fills, and the consolidated
// dense packing of tests/fluid/data/dense_250.txt.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "boundary/walls.hpp"
#include "core/overlap.hpp"
#include "core/particles.hpp"
#include "core/shape.hpp"
#include "util/error.hpp"
#include "util/random.hpp"

namespace polydem::test {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDensity = 2650.0;

// The study's three polygon types at scales 1.0, 0.8, 0.6 (millimetres), as in shapes.in:
// A10 A08 A06 B10 B08 B06 C10 C08 C06.
inline std::vector<Shape> study_shapes() {
  std::vector<Shape> out;
  const std::vector<Vec2> a{{0, 0}, {2.4, -0.3}, {3.2, 1.2}, {1.8, 2.6}, {-0.2, 1.6}};
  const std::vector<Vec2> b{{0, 0}, {2.0, -0.4}, {3.4, 0.4}, {3.6, 1.6}, {1.6, 2.2}, {0.2, 1.4}};
  const std::vector<Vec2> c{{0, 0}, {2.6, 0.2}, {2.2, 2.4}, {-0.2, 1.8}};
  const char* names[3][3] = {{"A10", "A08", "A06"}, {"B10", "B08", "B06"}, {"C10", "C08", "C06"}};
  const double scales[3] = {1.0e-3, 0.8e-3, 0.6e-3};
  const std::vector<Vec2>* types[3] = {&a, &b, &c};
  for (int t = 0; t < 3; ++t)
    for (int s = 0; s < 3; ++s) out.push_back(make_shape(names[t][s], *types[t], scales[s]));
  return out;
}

struct Scene {
  std::vector<Shape> shapes;
  Particles particles;
  Walls walls;
  double thickness = 1.0;

  std::size_t add(int shape, Vec2 x, double angle) {
    return particles.add(shapes[static_cast<std::size_t>(shape)], shape, 0, kDensity, thickness, x,
                         angle);
  }
  void set_box(double x0, double x1, double y0, double y1) {
    walls.active = true;
    walls.position = {x0, x1, y0, y1};
  }
  // Moves particle i (and its outline) by (dx, dy, dtheta).
  void move(std::size_t i, Vec2 dx, double dtheta) {
    particles.position[i] += dx;
    particles.angle[i] += dtheta;
    particles.update_outline(i, shapes[static_cast<std::size_t>(particles.shape[i])]);
  }
  void refresh_outlines() {
    for (std::size_t i = 0; i < particles.size(); ++i)
      particles.update_outline(i, shapes[static_cast<std::size_t>(particles.shape[i])]);
  }
  double solid_area() const {
    double a = 0.0;
    for (int s : particles.shape) a += shapes[static_cast<std::size_t>(s)].area;
    return a;
  }
};

// Random sequential filling of the box [0, w] x [0, h] with study polygons that do not overlap
// each other (tries up to `attempts` placements per particle; stops at n particles).
inline Scene random_fill(int n, double w, double h, unsigned seed, int attempts = 200) {
  Scene s;
  s.shapes = study_shapes();
  s.set_box(0.0, w, 0.0, h);
  Random rng(seed);
  for (int k = 0; k < n; ++k) {
    for (int a = 0; a < attempts; ++a) {
      const int shape = static_cast<int>(rng.uniform() * 9.0) % 9;
      const double r = s.shapes[static_cast<std::size_t>(shape)].radius;
      const Vec2 x{rng.uniform(r, w - r), rng.uniform(r, h - r)};
      const std::size_t i = s.add(shape, x, rng.uniform(0.0, 2.0 * kPi));
      bool free = true;
      for (std::size_t j = 0; j < i && free; ++j) {
        if (norm(s.particles.position[j] - x) > r + s.particles.radius[j]) continue;
        Overlap ov;
        free = !polygon_overlap(s.particles.outline(i), s.particles.vertex_count(i),
                                s.particles.outline(j), s.particles.vertex_count(j), ov);
      }
      if (free) break;
      // Drop the trial particle (it is the last one).
      s.particles.id.pop_back();
      s.particles.shape.pop_back();
      s.particles.material.pop_back();
      s.particles.mass.pop_back();
      s.particles.inertia.pop_back();
      s.particles.radius.pop_back();
      s.particles.position.pop_back();
      s.particles.angle.pop_back();
      s.particles.velocity.pop_back();
      s.particles.omega.pop_back();
      s.particles.force.pop_back();
      s.particles.torque.pop_back();
      s.particles.world_vertices.resize(static_cast<std::size_t>(s.particles.vertex_begin[i]));
      s.particles.vertex_begin.pop_back();
    }
  }
  return s;
}

// The consolidated dense sample of tests/fluid/data/dense_250.txt (see its header): 250 study
// polygons, frictionless consolidation to 200 kPa, walls as at the end.
inline Scene dense_packing() {
  const std::string path = std::string(POLYDEM_SOURCE_DIR) + "/tests/fluid/data/dense_250.txt";
  std::ifstream in(path);
  if (!in) throw Error("cannot open " + path);
  Scene s;
  s.shapes = study_shapes();
  std::string line;
  bool walls = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    if (!walls) {
      double x0, x1, y0, y1;
      words >> x0 >> x1 >> y0 >> y1;
      s.set_box(x0, x1, y0, y1);
      walls = true;
      continue;
    }
    int shape;
    double x, y, angle;
    words >> shape >> x >> y >> angle;
    s.add(shape, {x, y}, angle);
  }
  return s;
}

}  // namespace polydem::test

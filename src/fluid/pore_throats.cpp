#include "fluid/pore_throats.hpp"

#include <algorithm>
#include <utility>

#include "fluid/particle_bins.hpp"

namespace polydem {

namespace {

// The parameter interval [s0, s1] of the segment a + s (b - a), s in [0, 1], inside the convex,
// counter-clockwise polygon (Cyrus-Beck: the segment against each edge's half-plane). False when
// the segment misses it.
bool segment_inside(const Vec2* polygon, int n, Vec2 a, Vec2 b, double& s0, double& s1) {
  s0 = 0.0;
  s1 = 1.0;
  const Vec2 d = b - a;
  for (int k = 0; k < n; ++k) {
    const Vec2 p = polygon[k], edge = polygon[(k + 1) % n] - p;
    const Vec2 outward{edge.y, -edge.x};
    // Inside the edge's half-plane: dot(outward, a + s d - p) <= 0.
    const double at_a = dot(outward, a - p), slope = dot(outward, d);
    if (slope == 0.0) {
      if (at_a > 0.0) return false;
      continue;
    }
    const double s = -at_a / slope;
    if (slope > 0.0)
      s1 = std::min(s1, s);
    else
      s0 = std::max(s0, s);
    if (s0 >= s1) return false;
  }
  return true;
}

}  // namespace

const char* pipe_model_name(PipeModel model) {
  return model == PipeModel::kThroat ? "throat" : "uniform";
}

std::vector<double> throat_apertures(const PoreMesh& mesh,
                                     const std::vector<Vec2>& vertex_positions,
                                     const Particles& particles, const Walls& walls) {
  const Vec2 lo{walls.position[kLeft], walls.position[kBottom]};
  const Vec2 hi{walls.position[kRight], walls.position[kTop]};
  const ParticleBins bins(particles, lo, hi);
  std::vector<double> out(mesh.pipes.size());
  std::vector<std::pair<double, double>> solid;
  for (std::size_t k = 0; k < mesh.pipes.size(); ++k) {
    const Vec2 a = vertex_positions[static_cast<std::size_t>(mesh.pipes[k].vertex[0])];
    const Vec2 b = vertex_positions[static_cast<std::size_t>(mesh.pipes[k].vertex[1])];
    solid.clear();
    bins.for_each_near(
        {std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)},
        [&](int p) {
          const std::size_t i = static_cast<std::size_t>(p);
          double s0, s1;
          if (segment_inside(particles.outline(i), particles.vertex_count(i), a, b, s0, s1))
            solid.emplace_back(s0, s1);
        });
    // The union of the grains' intervals (overlapping grains count once), in a fixed order.
    std::sort(solid.begin(), solid.end());
    double covered = 0.0, reach = 0.0;
    for (const auto& [s0, s1] : solid) {
      const double from = std::max(s0, reach);
      if (s1 > from) covered += s1 - from;
      reach = std::max(reach, s1);
    }
    out[k] = std::max(0.0, 1.0 - covered) * norm(b - a);
  }
  return out;
}

double throat_diameter(double diameter, double aperture, double spacing) {
  return diameter * (aperture + kResidualThroat * spacing) / (kReferenceThroat * spacing);
}

}  // namespace polydem

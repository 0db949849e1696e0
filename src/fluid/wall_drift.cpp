#include "fluid/wall_drift.hpp"

namespace polydem {

void WallDrift::reset(const PoreMesh& mesh, const Walls& walls, double t) {
  thickness = t;
  walls_at_reset = walls.position;
  corner_applied.fill(0.0);
  // The corner rectangles of the box: to a pore at each corner.
  const unsigned corner_walls[4] = {(1u << kLeft) | (1u << kBottom),
                                    (1u << kRight) | (1u << kBottom), (1u << kLeft) | (1u << kTop),
                                    (1u << kRight) | (1u << kTop)};
  for (int c = 0; c < 4; ++c) {
    corner_pore[c] = -1;
    for (std::size_t i = 0; i < mesh.pore_count() && corner_pore[c] < 0; ++i)
      for (int v : mesh.triangles[i])
        if (mesh.vertices[v].walls == corner_walls[c]) corner_pore[c] = static_cast<int>(i);
  }
}

void WallDrift::correct(const Walls& walls, std::vector<double>& volume) {
  std::array<double, kWallCount> dw{};
  for (int s = 0; s < kWallCount; ++s) dw[s] = walls.position[s] - walls_at_reset[s];
  // W H = (R - L)(T - B): the second-order terms, one per corner.
  const double term[4] = {dw[kLeft] * dw[kBottom], -dw[kRight] * dw[kBottom], -dw[kLeft] * dw[kTop],
                          dw[kRight] * dw[kTop]};
  for (int c = 0; c < 4; ++c) {
    if (corner_pore[c] < 0) continue;
    const double correction = thickness * term[c];
    volume[static_cast<std::size_t>(corner_pore[c])] += correction - corner_applied[c];
    corner_applied[c] = correction;
  }
}

}  // namespace polydem

#include "core/neighbor_grid.hpp"

#include <algorithm>
#include <cmath>

namespace polydem {

bool NeighborGrid::moved_beyond_skin(const Particles& p, std::size_t first,
                                     std::size_t last) const {
  // Two particles approaching each other can close the gap by twice the largest displacement.
  const double limit2 = 0.25 * skin_ * skin_;
  for (std::size_t i = first; i < last; ++i) {
    if (norm2(p.position[i] - reference_position_[i]) > limit2) return true;
  }
  return false;
}

void NeighborGrid::build(const Particles& p, std::vector<PairIndex>& pairs) {
  pairs.clear();
  const int n = static_cast<int>(p.size());
  reference_position_ = p.position;
  built_ = true;
  ++builds_;
  if (n < 2) return;

  double rmax = 0.0;
  Vec2 lo = p.position[0];
  Vec2 hi = p.position[0];
  for (int i = 0; i < n; ++i) {
    rmax = std::max(rmax, p.radius[i]);
    lo.x = std::min(lo.x, p.position[i].x);
    lo.y = std::min(lo.y, p.position[i].y);
    hi.x = std::max(hi.x, p.position[i].x);
    hi.y = std::max(hi.y, p.position[i].y);
  }
  // A cell at least as wide as the largest interaction distance: neighbours are in the 3x3 block.
  const double cell = 2.0 * rmax + skin_;
  const auto cells_along = [&](double extent) {
    return std::max(1, std::min(1 << 15, static_cast<int>(extent / cell) + 1));
  };
  const int nx = cells_along(hi.x - lo.x);
  const int ny = cells_along(hi.y - lo.y);
  const auto cell_of = [&](Vec2 x) {
    const int cx = std::min(nx - 1, static_cast<int>((x.x - lo.x) / cell));
    const int cy = std::min(ny - 1, static_cast<int>((x.y - lo.y) / cell));
    return cy * nx + cx;
  };

  // Counting sort of particles into cells (stable: ascending index within a cell).
  cell_start_.assign(static_cast<std::size_t>(nx) * ny + 1, 0);
  particle_cell_.resize(n);
  for (int i = 0; i < n; ++i) {
    particle_cell_[i] = cell_of(p.position[i]);
    ++cell_start_[particle_cell_[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_particles_.resize(n);
  {
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (int i = 0; i < n; ++i) cell_particles_[fill[particle_cell_[i]]++] = i;
  }

  for (int i = 0; i < n; ++i) {
    const int c = particle_cell_[i];
    const int cx = c % nx;
    const int cy = c / nx;
    for (int dy = -1; dy <= 1; ++dy) {
      const int y = cy + dy;
      if (y < 0 || y >= ny) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = cx + dx;
        if (x < 0 || x >= nx) continue;
        const int other = y * nx + x;
        for (int k = cell_start_[other]; k < cell_start_[other + 1]; ++k) {
          const int j = cell_particles_[k];
          if (j <= i) continue;
          const double reach = p.radius[i] + p.radius[j] + skin_;
          if (norm2(p.position[j] - p.position[i]) < reach * reach) pairs.push_back({i, j});
        }
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
}

}  // namespace polydem

#include "fluid/particle_bins.hpp"

namespace polydem {

ParticleBins::ParticleBins(const Particles& particles, Vec2 lo, Vec2 hi) : origin_(lo) {
  const std::size_t n = particles.size();
  double largest = 0.0;
  for (double r : particles.radius) largest = std::max(largest, r);
  reach_ = largest;
  constexpr int kMaxCells = 2048;
  const double width = std::max(hi.x - lo.x, 0.0), height = std::max(hi.y - lo.y, 0.0);
  // Twice the largest radius, or more in a box much larger than its grains: at most about
  // kCellsPerParticle cells per particle, so that a query over a large box (a long pore of an
  // almost empty box) visits few empty cells. In a packed sample the first bound holds.
  constexpr double kCellsPerParticle = 4.0;
  const double side = std::max(
      2.0 * largest, std::sqrt(width * height / (kCellsPerParticle * std::max<double>(n, 1))));
  if (side > 0.0) {
    // Clamped in floating point (a length of inf or NaN makes one cell).
    const auto cells_along = [&](double length) {
      const double c = std::ceil(length / side);
      return c >= 1.0 ? static_cast<int>(std::min(c, double(kMaxCells))) : 1;
    };
    nx_ = cells_along(width);
    ny_ = cells_along(height);
    inverse_ = 1.0 / std::max({side, width / kMaxCells, height / kMaxCells});
  }
  box_lo_.resize(n);
  box_hi_.resize(n);
  std::vector<int> cell(n);
  cell_begin_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2* v = particles.outline(i);
    Vec2 blo = v[0], bhi = v[0];
    for (int k = 1; k < particles.vertex_count(i); ++k) {
      blo = {std::min(blo.x, v[k].x), std::min(blo.y, v[k].y)};
      bhi = {std::max(bhi.x, v[k].x), std::max(bhi.y, v[k].y)};
    }
    box_lo_[i] = blo;
    box_hi_[i] = bhi;
    const Vec2 x = particles.position[i];
    cell[i] = cell_y(x.y) * nx_ + cell_x(x.x);
    ++cell_begin_[static_cast<std::size_t>(cell[i]) + 1];
  }
  for (std::size_t c = 1; c < cell_begin_.size(); ++c) cell_begin_[c] += cell_begin_[c - 1];
  // Filled in id order: the order of a query depends on the ids and positions, not on storage.
  items_.resize(n);
  std::vector<int> fill(cell_begin_.begin(), cell_begin_.end() - 1);
  for (int index : particles.index_of_id()) items_[fill[cell[index]]++] = index;
}

}  // namespace polydem

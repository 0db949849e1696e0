#include "fluid/particle_bins.hpp"

namespace polydem {

GridCells grid_cells(double width, double height, double min_side, std::size_t items,
                     int max_cells) {
  constexpr double kCellsPerItem = 4.0;
  const double side =
      std::max(min_side, std::sqrt(width * height / (kCellsPerItem * std::max<double>(items, 1))));
  GridCells g;
  if (!(side > 0.0)) return g;
  const double most = max_cells;
  const auto along = [&](double length) {
    const double c = std::ceil(length / side);
    return c >= 1.0 ? static_cast<int>(std::min(c, most)) : 1;
  };
  g.nx = along(width);
  g.ny = along(height);
  g.inverse = 1.0 / std::max({side, width / most, height / most});
  return g;
}

ParticleBins::ParticleBins(const Particles& particles, Vec2 lo, Vec2 hi) : origin_(lo) {
  const std::size_t n = particles.size();
  double largest = 0.0;
  for (double r : particles.radius) largest = std::max(largest, r);
  reach_ = largest;
  // Cells of twice the largest radius: in a packed sample the 4 cells per particle of
  // grid_cells are fewer.
  const GridCells cells =
      grid_cells(std::max(hi.x - lo.x, 0.0), std::max(hi.y - lo.y, 0.0), 2.0 * largest, n, 2048);
  nx_ = cells.nx;
  ny_ = cells.ny;
  inverse_ = cells.inverse;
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

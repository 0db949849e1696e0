#pragma once
// Broad phase of the pore geometry: the particles binned by centroid on a uniform grid, each with
// the bounding box of its world outline. A query visits the particles whose box meets a given
// box, in an order that depends on the particle ids and positions alone (cells in row order, a
// cell's particles in id order).
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/particles.hpp"

namespace polydem {

// The cells of a uniform grid over a box of width x height: of side min_side, or larger where
// that would make more than about 4 cells per item (so that a query over a large box, a long
// pore of an almost empty box, meets few empty cells), at most max_cells along an axis. The
// counts are clamped in floating point (a length of inf or NaN makes one cell); inverse is
// 1 / the cell side, widened so that max_cells cover the box.
struct GridCells {
  int nx = 1, ny = 1;
  double inverse = 1.0;
};
GridCells grid_cells(double width, double height, double min_side, std::size_t items,
                     int max_cells);

// The cell, 0 .. count - 1, of a coordinate `offset` from the grid's origin; clamped in floating
// point first (a far or non-finite coordinate maps to a border cell).
inline int grid_cell(double offset, double inverse, int count) {
  double c = std::floor(offset * inverse);
  if (!(c >= 0.0)) c = 0.0;
  if (c > count - 1) c = count - 1;
  return static_cast<int>(c);
}

class ParticleBins {
public:
  // Cells cover [lo, hi] (particles outside go to the border cells), of side twice the largest
  // bounding radius, larger where that would make more than about 4 cells per particle (at most
  // 2048 cells along an axis).
  ParticleBins(const Particles& particles, Vec2 lo, Vec2 hi);

  // Calls visit(index) for every particle whose outline's box meets [lo, hi].
  template <class Visit>
  void for_each_near(Vec2 lo, Vec2 hi, Visit&& visit) const {
    const int x0 = cell_x(lo.x - reach_), x1 = cell_x(hi.x + reach_);
    const int y0 = cell_y(lo.y - reach_), y1 = cell_y(hi.y + reach_);
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) {
        const int cell = cy * nx_ + cx;
        for (int k = cell_begin_[cell]; k < cell_begin_[cell + 1]; ++k) {
          const int p = items_[k];
          const Vec2 blo = box_lo_[p], bhi = box_hi_[p];
          if (blo.x <= hi.x && bhi.x >= lo.x && blo.y <= hi.y && bhi.y >= lo.y) visit(p);
        }
      }
  }

  int cell_count() const { return nx_ * ny_; }

private:
  int cell_x(double x) const { return grid_cell(x - origin_.x, inverse_, nx_); }
  int cell_y(double y) const { return grid_cell(y - origin_.y, inverse_, ny_); }

  Vec2 origin_;
  double inverse_ = 1.0;  // 1 / cell side
  double reach_ = 0.0;  // largest bounding radius: how far a particle's box reaches out of its cell
  int nx_ = 1, ny_ = 1;
  std::vector<int> cell_begin_;
  std::vector<int> items_;
  std::vector<Vec2> box_lo_, box_hi_;  // per storage index
};

}  // namespace polydem

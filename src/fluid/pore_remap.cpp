#include "fluid/pore_remap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "core/clip.hpp"
#include "fluid/particle_bins.hpp"
#include "fluid/pore_geometry.hpp"

namespace polydem {
namespace {

using Key = std::array<std::int64_t, 3>;

Key sorted_key(const PoreMesh& mesh, std::size_t pore) {
  const auto& t = mesh.triangles[pore];
  Key k{mesh.vertices[t[0]].key, mesh.vertices[t[1]].key, mesh.vertices[t[2]].key};
  std::sort(k.begin(), k.end());
  return k;
}

struct Box {
  Vec2 lo, hi;
};

Box box_of(const Vec2* v, int n) {
  Box b{v[0], v[0]};
  for (int k = 1; k < n; ++k) {
    b.lo = {std::min(b.lo.x, v[k].x), std::min(b.lo.y, v[k].y)};
    b.hi = {std::max(b.hi.x, v[k].x), std::max(b.hi.y, v[k].y)};
  }
  return b;
}

// The changed new triangles on a uniform grid (a triangle in every cell its box meets, cells of
// at least cell_side: grid_cells); a query lists each candidate once, in increasing pore order.
class TriangleBins {
public:
  TriangleBins(const std::vector<int>& pores, const std::vector<Box>& boxes, Box domain,
               double cell_side)
      : origin_(domain.lo), seen_(pores.size(), 0) {
    const GridCells cells =
        grid_cells(std::max(domain.hi.x - domain.lo.x, 0.0),
                   std::max(domain.hi.y - domain.lo.y, 0.0), cell_side, pores.size(), 1024);
    nx_ = cells.nx;
    ny_ = cells.ny;
    inverse_ = cells.inverse;
    cells_.resize(static_cast<std::size_t>(nx_) * ny_);
    for (std::size_t m = 0; m < pores.size(); ++m) {
      const Box& b = boxes[m];
      for (int cy = cell(b.lo.y - origin_.y, ny_); cy <= cell(b.hi.y - origin_.y, ny_); ++cy)
        for (int cx = cell(b.lo.x - origin_.x, nx_); cx <= cell(b.hi.x - origin_.x, nx_); ++cx)
          cells_[static_cast<std::size_t>(cy) * nx_ + cx].push_back(static_cast<int>(m));
    }
  }
  // Indices m into the `pores` given at construction.
  void query(const Box& b, std::vector<int>& out) {
    out.clear();
    for (int cy = cell(b.lo.y - origin_.y, ny_); cy <= cell(b.hi.y - origin_.y, ny_); ++cy)
      for (int cx = cell(b.lo.x - origin_.x, nx_); cx <= cell(b.hi.x - origin_.x, nx_); ++cx)
        for (int m : cells_[static_cast<std::size_t>(cy) * nx_ + cx])
          if (!seen_[m]) {
            seen_[m] = 1;
            out.push_back(m);
          }
    for (int m : out) seen_[m] = 0;
    std::sort(out.begin(), out.end());
  }

private:
  int cell(double offset, int count) const { return grid_cell(offset, inverse_, count); }
  Vec2 origin_;
  double inverse_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;
  std::vector<char> seen_;  // by index m, all 0 between queries
};

// The old triangle as a counter-clockwise region (a turned-over one reversed).
void ccw_triangle(const PoreMesh& mesh, const std::vector<Vec2>& x, std::size_t pore, Vec2 out[3]) {
  const auto& t = mesh.triangles[pore];
  out[0] = x[t[0]];
  out[1] = x[t[1]];
  out[2] = x[t[2]];
  if (cross(out[1] - out[0], out[2] - out[0]) < 0.0) std::swap(out[1], out[2]);
}

// Area and void area of the convex polygon q (n vertices): its area minus the solid of the
// polygons in it (counted as in the pore volumes), at least 0.
struct Piece {
  double area = 0.0;
  double void_area = 0.0;
};

Piece piece_of(const Vec2* q, int n, const Particles& particles, const ParticleBins& bins) {
  Piece piece;
  for (int k = 1; k + 1 < n; ++k) piece.area += 0.5 * cross(q[k] - q[0], q[k + 1] - q[0]);
  if (!(piece.area > 0.0)) return Piece{};
  const Box b = box_of(q, n);
  double solid = 0.0;
  bins.for_each_near(b.lo, b.hi, [&](int p) {
    const std::size_t i = static_cast<std::size_t>(p);
    solid += convex_intersection_area(particles.outline(i), particles.vertex_count(i), q, n);
  });
  piece.void_area = std::max(piece.area - solid, 0.0);
  return piece;
}

// The new pore whose centre is nearest x.
int nearest_pore(const PoreMesh& mesh, const std::vector<Vec2>& positions, Vec2 x) {
  int nearest = 0;
  double best = INFINITY;
  for (std::size_t k = 0; k < mesh.pore_count(); ++k) {
    const double d = norm2(pore_centre(mesh, positions, k) - x);
    if (d < best) {
      best = d;
      nearest = static_cast<int>(k);
    }
  }
  return nearest;
}

}  // namespace

RemapWeights remap_weights(const PoreMesh& old_mesh, const std::vector<Vec2>& old_positions,
                           const PoreMesh& new_mesh, const std::vector<Vec2>& new_positions,
                           const Particles& particles, const Walls& walls, RemapStats* stats) {
  const std::size_t old_count = old_mesh.pore_count(), new_count = new_mesh.pore_count();
  RemapWeights out;
  out.old_count = old_count;
  out.new_count = new_count;
  auto add = [&out](int from, int to, double fraction) {
    out.from.push_back(from);
    out.to.push_back(to);
    out.fraction.push_back(fraction);
  };
  // Same vertices, same triangle.
  std::vector<std::pair<Key, int>> new_keys(new_count);
  for (std::size_t k = 0; k < new_count; ++k)
    new_keys[k] = {sorted_key(new_mesh, k), static_cast<int>(k)};
  std::sort(new_keys.begin(), new_keys.end());
  std::vector<char> new_matched(new_count, 0);
  std::vector<int> changed_old;
  for (std::size_t j = 0; j < old_count; ++j) {
    const Key key = sorted_key(old_mesh, j);
    const auto it = std::lower_bound(new_keys.begin(), new_keys.end(), std::make_pair(key, -1));
    if (it != new_keys.end() && it->first == key && !new_matched[it->second]) {
      add(static_cast<int>(j), it->second, 1.0);
      new_matched[it->second] = 1;
    } else {
      changed_old.push_back(static_cast<int>(j));
    }
  }
  std::vector<int> changed_new;
  std::vector<Box> boxes;
  for (std::size_t k = 0; k < new_count; ++k) {
    if (new_matched[k]) continue;
    changed_new.push_back(static_cast<int>(k));
    Vec2 t[3];
    ccw_triangle(new_mesh, new_positions, k, t);
    boxes.push_back(box_of(t, 3));
  }
  if (stats != nullptr) {
    stats->same_as_old.assign(new_count, -1);
    for (std::size_t j = 0; j < old_count; ++j) {
      const Key key = sorted_key(old_mesh, j);
      const auto it = std::lower_bound(new_keys.begin(), new_keys.end(), std::make_pair(key, -1));
      if (it != new_keys.end() && it->first == key)
        stats->same_as_old[it->second] = static_cast<int>(j);
    }
    stats->unchanged = static_cast<int>(new_count - changed_new.size());
    stats->changed_old = static_cast<int>(changed_old.size());
    stats->changed_new = static_cast<int>(changed_new.size());
  }
  if (changed_old.empty()) return out;

  const Box domain{{walls.position[kLeft], walls.position[kBottom]},
                   {walls.position[kRight], walls.position[kTop]}};
  TriangleBins triangles(changed_new, boxes, domain, std::max(new_mesh.spacing, 1e-12));
  const ParticleBins bins(particles, domain.lo, domain.hi);
  std::vector<int> candidates;
  struct Share {
    int pore;
    double void_area, area;
  };
  std::vector<Share> shares;
  for (int j : changed_old) {
    Vec2 old_tri[3];
    ccw_triangle(old_mesh, old_positions, static_cast<std::size_t>(j), old_tri);
    const Box b = box_of(old_tri, 3);
    triangles.query(b, candidates);
    shares.clear();
    double total = 0.0, total_area = 0.0;
    for (int m : candidates) {
      const Box& nb = boxes[static_cast<std::size_t>(m)];
      if (nb.lo.x > b.hi.x || nb.hi.x < b.lo.x || nb.lo.y > b.hi.y || nb.hi.y < b.lo.y) continue;
      Vec2 new_tri[3];
      ccw_triangle(new_mesh, new_positions, static_cast<std::size_t>(changed_new[m]), new_tri);
      Vec2 overlap[kMaxVertices + kMaxClipperVertices];
      const int n = convex_intersection(new_tri, 3, old_tri, 3, overlap);
      if (n < 3) continue;
      const Piece piece = piece_of(overlap, n, particles, bins);
      if (!(piece.area > 0.0)) continue;
      shares.push_back({changed_new[m], piece.void_area, piece.area});
      total += piece.void_area;
      total_area += piece.area;
    }
    if (total > 0.0) {  // by void
      for (const Share& share : shares) add(j, share.pore, share.void_area / total);
    } else if (total_area > 0.0) {  // an old pore all solid: by area
      for (const Share& share : shares) add(j, share.pore, share.area / total_area);
    } else {  // no area: all to the new pore nearest the old centre
      add(j, nearest_pore(new_mesh, new_positions, (old_tri[0] + old_tri[1] + old_tri[2]) / 3.0),
          1.0);
    }
  }
  return out;
}

std::vector<double> remap_amounts(const RemapWeights& w, const std::vector<double>& old_amount) {
  std::vector<double> amount(w.new_count, 0.0);
  for (std::size_t k = 0; k < w.from.size(); ++k)
    amount[w.to[k]] += old_amount[w.from[k]] * w.fraction[k];
  return amount;
}

std::vector<double> remap_pressures(const RemapWeights& w, const std::vector<double>& old_storage,
                                    const std::vector<double>& old_pressure) {
  std::vector<double> weighted(old_storage.size());
  double sum = 0.0, total = 0.0;
  for (std::size_t j = 0; j < old_storage.size(); ++j) {
    weighted[j] = old_storage[j] * old_pressure[j];
    sum += weighted[j];
    total += old_storage[j];
  }
  const std::vector<double> numerator = remap_amounts(w, weighted);
  const std::vector<double> denominator = remap_amounts(w, old_storage);
  const double mean = total > 0.0 ? sum / total : 0.0;
  std::vector<double> pressure(w.new_count);
  for (std::size_t k = 0; k < pressure.size(); ++k)
    pressure[k] = denominator[k] > 0.0 ? numerator[k] / denominator[k] : mean;
  return pressure;
}

}  // namespace polydem

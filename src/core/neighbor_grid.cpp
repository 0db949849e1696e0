#include "core/neighbor_grid.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "util/error.hpp"

namespace polydem {

namespace {

// Cell coordinates are clamped to [0, kMaxCell] before the conversion to an integer, so that
// any spread (even one that overflows to inf) gives a defined cell; particles beyond 2^40 cells
// from the lowest one would share cells, which costs time but never a pair (the distance test
// decides).
constexpr double kMaxCell = 1099511627776.0;  // 2^40

// offset >= 0, so the conversion (truncation) is the floor.
std::int64_t cell_coordinate(double offset, double cell) {
  return static_cast<std::int64_t>(std::min(offset / cell, kMaxCell));
}

// A mix of the two cell coordinates (multiplicative hashing, then the high bits folded in).
std::uint64_t hash_cell(std::int64_t x, std::int64_t y) {
  std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ULL ^
                    static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4FULL;
  return h ^ (h >> 31);
}

[[noreturn]] void refuse_position(const Particles& p, std::size_t i) {
  std::ostringstream os;
  const auto text = [&os](double v) -> std::ostream& {
    return std::isnan(v) ? os << "nan" : os << v;
  };
  os << "particle " << p.id[i] << " has a position that is not a finite number (";
  text(p.position[i].x) << ", ";
  text(p.position[i].y) << ")";
  throw Error(os.str());
}

}  // namespace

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
  double rmax = 0.0;
  Vec2 lo = n > 0 ? p.position[0] : Vec2{};
  Vec2 hi = lo;
  for (int i = 0; i < n; ++i) {
    const Vec2 x = p.position[i];
    if (!std::isfinite(x.x) || !std::isfinite(x.y)) refuse_position(p, i);
    rmax = std::max(rmax, p.radius[i]);
    lo.x = std::min(lo.x, x.x);
    lo.y = std::min(lo.y, x.y);
    hi.x = std::max(hi.x, x.x);
    hi.y = std::max(hi.y, x.y);
  }
  reference_position_ = p.position;
  built_ = true;
  ++builds_;
  if (n < 2) return;

  // A cell at least as wide as the largest interaction distance: neighbours are in the 3x3 block.
  // (Bounding radii are positive; the guard keeps a zero out of the divisions below.)
  const double cell = 2.0 * rmax + skin_ > 0.0 ? 2.0 * rmax + skin_ : 1.0;
  const std::int64_t nx = cell_coordinate(hi.x - lo.x, cell) + 1;
  const std::int64_t ny = cell_coordinate(hi.y - lo.y, cell) + 1;
  // Dense cells when the box holds at most 2N of them; else a hash table of 2N to 4N buckets.
  const double limit = 2.0 * n;
  const bool dense = static_cast<double>(nx) * static_cast<double>(ny) <= limit;
  std::uint64_t mask = 1;
  while (static_cast<double>(mask) < limit) mask <<= 1;
  const std::size_t buckets = dense ? static_cast<std::size_t>(nx * ny) : mask;
  --mask;
  const auto bucket_of = [&](std::int64_t x, std::int64_t y) -> std::int64_t {
    return dense ? y * nx + x : static_cast<std::int64_t>(hash_cell(x, y) & mask);
  };

  // Counting sort of particles into buckets (stable: ascending index within a bucket).
  cell_start_.assign(buckets + 1, 0);
  particle_bucket_.resize(n);
  particle_cell_.resize(n);
  for (int i = 0; i < n; ++i) {
    const Cell c{cell_coordinate(p.position[i].x - lo.x, cell),
                 cell_coordinate(p.position[i].y - lo.y, cell)};
    particle_cell_[i] = c;
    particle_bucket_[i] = static_cast<int>(bucket_of(c.x, c.y));
    ++cell_start_[particle_bucket_[i] + 1];
  }
  for (std::size_t b = 1; b < cell_start_.size(); ++b) cell_start_[b] += cell_start_[b - 1];
  cell_particles_.resize(n);
  {
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (int i = 0; i < n; ++i) cell_particles_[fill[particle_bucket_[i]]++] = i;
  }

  const auto add_if_near = [&](int i, int j) {
    const double reach = p.radius[i] + p.radius[j] + skin_;
    if (norm2(p.position[j] - p.position[i]) < reach * reach) pairs.push_back({i, j});
  };
  for (int i = 0; i < n; ++i) {
    const Cell c = particle_cell_[i];
    for (std::int64_t y = c.y - 1; y <= c.y + 1; ++y) {
      if (dense) {
        // The three cells of a row are consecutive buckets: one range.
        if (y < 0 || y >= ny) continue;
        const std::int64_t first = y * nx + std::max<std::int64_t>(c.x - 1, 0);
        const std::int64_t last = y * nx + std::min<std::int64_t>(c.x + 1, nx - 1);
        for (int k = cell_start_[first]; k < cell_start_[last + 1]; ++k)
          if (cell_particles_[k] > i) add_if_near(i, cell_particles_[k]);
        continue;
      }
      for (std::int64_t x = c.x - 1; x <= c.x + 1; ++x) {
        const std::int64_t b = bucket_of(x, y);
        for (int k = cell_start_[b]; k < cell_start_[b + 1]; ++k) {
          const int j = cell_particles_[k];
          // A hash bucket holds other cells too.
          if (j > i && particle_cell_[j].x == x && particle_cell_[j].y == y) add_if_near(i, j);
        }
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
}

}  // namespace polydem

#pragma once
// Broad phase: candidate pairs of particles whose bounding circles come within a skin of each
// other, found on a uniform cell grid (cost linear in N). The list stays valid until some
// particle has moved more than skin/2 since the build (rotation does not matter: the bounding
// circle is centred on the centroid). Pairs are sorted by (i, j), i < j, so the order of every
// sum over pairs is a function of the state alone.
//
// Memory and time are bounded by the number of particles whatever their spread: when the
// particles' bounding box holds at most about 2N cells the cells are stored densely (a packed
// sample), else (a few particles far apart, or tiny particles in a large box) the cells are
// hashed into a table of about 2N buckets and a candidate is kept only if its cell is the one
// looked for. A non-finite position is refused with an error naming the particle.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/particles.hpp"

namespace polydem {

struct PairIndex {
  std::int32_t i;
  std::int32_t j;
  bool operator<(const PairIndex& o) const { return i < o.i || (i == o.i && j < o.j); }
  bool operator==(const PairIndex& o) const { return i == o.i && j == o.j; }
};

class NeighborGrid {
public:
  void set_skin(double skin) { skin_ = skin; }
  double skin() const { return skin_; }

  // True when the list must be rebuilt before the next contact search.
  bool needs_rebuild(const Particles& p) const {
    return !valid_for(p) || moved_beyond_skin(p, 0, p.size());
  }
  // The list was built for this many particles and not invalidated since.
  bool valid_for(const Particles& p) const {
    return built_ && reference_position_.size() == p.size();
  }
  // Some particle of first <= i < last has moved more than skin/2 since the build (a valid
  // list needed). Reads those particles only: each thread checks the particles it moved.
  bool moved_beyond_skin(const Particles& p, std::size_t first, std::size_t last) const;
  // Builds the sorted candidate list into `pairs`. Throws polydem::Error for a particle whose
  // position is not finite.
  void build(const Particles& p, std::vector<PairIndex>& pairs);
  void invalidate() { built_ = false; }
  long builds() const { return builds_; }
  // Buckets of the last build (dense cells or hash buckets): at most about 2N (tests).
  std::size_t buckets() const { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }

private:
  struct Cell {
    std::int64_t x;
    std::int64_t y;
  };
  double skin_ = 0.0;
  bool built_ = false;
  long builds_ = 0;
  std::vector<Vec2> reference_position_;
  // Scratch, kept to avoid reallocation.
  std::vector<int> cell_start_;
  std::vector<int> cell_particles_;
  std::vector<int> particle_bucket_;
  std::vector<Cell> particle_cell_;
};

}  // namespace polydem

#pragma once
// Particle-particle contacts: the candidate pairs of the broad phase, the tangential history of
// each pair, and the result of the last force evaluation (kept for measurements and dumps).
// Every array is indexed by the pair's position in `pairs`, sorted by (i, j).
#include <cstdint>
#include <vector>

#include "core/neighbor_grid.hpp"
#include "core/particles.hpp"
#include "physics/contact_law.hpp"
#include "physics/material.hpp"

namespace polydem {

struct ContactList {
  std::vector<PairIndex> pairs;
  std::vector<double> tangential;  // stored tangential force on i along perp(normal); 0 if apart

  // Last evaluation.
  std::vector<std::uint8_t> touching;
  std::vector<std::uint8_t> sliding;
  std::vector<Vec2> force;   // on particle i (the force on j is the opposite)
  std::vector<Vec2> point;   // force point (overlap centroid)
  std::vector<Vec2> normal;  // from i to j
  std::vector<double> normal_force;
  std::vector<double> overlap_area;
  std::vector<double> depth;  // mean penetration depth area / chord (m)

  // The pairs of each particle, for summing forces per particle in parallel: entries
  // particle_pairs[particle_begin[i] .. particle_begin[i+1]) are 2 k + (1 if i is the pair's j),
  // in ascending k, so each particle's sum runs in the same order as a serial loop over pairs.
  std::vector<int> particle_begin;
  std::vector<int> particle_pairs;
  void index_by_particle(std::size_t particle_count);

  std::size_t size() const { return pairs.size(); }
  std::size_t touching_count() const;

  // Replaces the candidate pairs by `fresh` (sorted), keeping the tangential history of pairs
  // present in both lists and the evaluation results sized to match.
  void replace_pairs(std::vector<PairIndex>& fresh);
  void clear();
};

// Table of pair properties for every pair of materials.
class PairTable {
public:
  void build(const std::vector<Material>& materials);
  const PairProperties& get(int a, int b) const { return table_[a * count_ + b]; }

private:
  int count_ = 0;
  std::vector<PairProperties> table_;
};

struct PairForceStats {
  double max_depth_ratio = 0.0;  // largest depth / (smaller particle radius)
  int worst_pair = -1;
};

// Evaluates every candidate pair (in parallel; each pair writes only its own slots) and then
// adds the forces and torques to the particles in pair order (serial, so the sums do not
// depend on the number of threads).
// With update_history false the stored tangential forces are left as they are.
PairForceStats compute_pair_forces(Particles& p, const PairTable& props,
                                   const ContactSettings& settings, double dt, bool update_history,
                                   ContactList& contacts);

}  // namespace polydem

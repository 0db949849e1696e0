#pragma once
// Particle-particle contacts: the candidate pairs of the broad phase, the tangential history of
// each pair, and the result of the last force evaluation (kept for measurements and dumps).
// Every array is indexed by the pair's position in `pairs`, sorted by (i, j).
#include <cstdint>
#include <vector>

#include "core/neighbor_grid.hpp"
#include "core/particles.hpp"
#include "core/separation.hpp"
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
  // What the pair cost to evaluate: 0 bounding circles apart, 1 near miss, 2 overlap. Only for
  // sharing the work between threads (WorkSplit).
  std::vector<std::uint8_t> cost;
  // The edge that kept the pair apart at the last evaluation (core/separation.hpp), tried first
  // at the next. Work only: what it holds never changes a result, so it is not saved in restarts
  // and a renumbering clears it.
  std::vector<SeparatingEdge> separating_edge;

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
  // After particles moved in storage (particle i is now new_index[i]): renames the pairs, keeps
  // each pair's history and cost (the stored scalar is the same seen from either particle: the
  // force on j along perp(n_ji) equals the force on i along perp(n_ij)), sorts again by (i, j) and
  // clears the results of the last evaluation (the next force evaluation fills them).
  void renumber(const std::vector<int>& new_index);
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

// Evaluates the candidate pairs first <= k < last: overlap, force and flags into each pair's own
// slots, so disjoint ranges can run on different threads. `stats` takes the deepest overlap of
// the range (the first pair on a tie, as a serial loop would). With update_history false the
// stored tangential forces are left as they are. `field`: the imposed deformation, for a
// dashpot in the relative frame (ContactSettings::frame).
void evaluate_pairs(const Particles& p, const PairTable& props, const ContactSettings& settings,
                    const VelocityField& field, double dt, bool update_history,
                    ContactList& contacts, long first, long last, PairForceStats& stats);

// Adds to (force, torque) the forces of particle i's touching pairs of the last evaluation, in
// ascending pair order: the same operations in the same order as a serial loop over the pairs,
// for any number of threads. Needs contacts.index_by_particle.
inline void add_pair_forces(const ContactList& c, Vec2 x, std::size_t i, Vec2& force,
                            double& torque) {
  for (int e = c.particle_begin[i]; e < c.particle_begin[i + 1]; ++e) {
    const int k = c.particle_pairs[e] >> 1;
    if (!c.touching[k]) continue;
    const Vec2 f = c.force[k];
    if (c.particle_pairs[e] & 1) {
      force -= f;
      torque -= cross(c.point[k] - x, f);
    } else {
      force += f;
      torque += cross(c.point[k] - x, f);
    }
  }
}

}  // namespace polydem

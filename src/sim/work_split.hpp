#pragma once
// Who computes what in a step: part t (one per thread) takes the particles
// [first_particle(t), last_particle(t)) and the pairs whose first particle is among them,
// [first_pair(t), last_pair(t)) (pairs are sorted by their first particle). With the storage
// sorted along rows of bins, a part is a band of the sample: the thread that updates a
// particle is the one that reads it first in the next contact loop, so little data moves
// between the cores' caches.
//
// The split is made so that the parts cost about the same: each particle counts for its own
// update plus its pairs by the cost of their last evaluation (far, near miss, overlap), and
// that estimate is corrected by the time each part really took since the last split: the
// particles of a part that took longer per unit of estimate count for more (the estimate misses
// cache effects and differences between the threads; repeated splits converge on equal times
// either way). Only the assignment of
// work depends on timing; every item is computed the same whoever computes it, so results do
// not.
#include <cstddef>
#include <vector>

#include "physics/contacts.hpp"

namespace polydem {

class WorkSplit {
public:
  // Makes a new split when the number of parts, particles or pairs changed, when pairs_changed
  // (a new candidate list), or every kInterval calls; else keeps the current one.
  void update(const ContactList& contacts, std::size_t particle_count, int parts,
              bool pairs_changed);

  int parts() const { return static_cast<int>(particles_.size()) - 1; }
  long first_particle(int t) const { return particles_[t]; }
  long last_particle(int t) const { return particles_[t + 1]; }
  long first_pair(int t) const { return pairs_[t]; }
  long last_pair(int t) const { return pairs_[t + 1]; }
  std::size_t particle_count() const { return static_cast<std::size_t>(particles_.back()); }

  // Time part t took (called by the thread doing it: one slot per part).
  void add_seconds(int t, double seconds) { seconds_[t] += seconds; }

  static constexpr long kInterval = 100;

private:
  std::vector<long> particles_{0, 0};
  std::vector<long> pairs_{0, 0};
  std::vector<double> seconds_{0.0};
  long age_ = 0;
};

}  // namespace polydem

#pragma once
// Who computes what in a step, one part per thread, in the two phases of the step (separated
// by a barrier): in the pair phase part t evaluates the pairs [first_pair(t), last_pair(t)),
// whole particles' worth of pairs (pairs are sorted by their first particle); in the particle
// phase it sums, moves and checks the particles [first_particle(t), last_particle(t)). With the
// storage sorted along rows of bins, a part is a band of the sample, nearly the same band in
// both phases (their boundaries differ by the difference in cost between the bands, a few per
// cent of the particles on the study's samples): the thread that moves a particle is mostly
// the one that reads it in the next contact loop, so little data moves between the caches.
//
// Each phase is split so that its parts cost about the same (a thread that finishes early
// waits at the barrier): in the pair phase a particle counts for its pairs by the cost of their
// last evaluation (far, near miss, overlap), in the particle phase for its update and its pair
// entries. Each estimate is corrected by the time the parts of that phase took since the last
// split: the particles of a part that took longer per unit of estimate count for more (the
// estimate misses cache effects and differences between the threads; repeated splits converge
// on equal times either way). Only the assignment of work depends on timing; every item is
// computed the same whoever computes it, so results do not.
#include <array>
#include <cstddef>
#include <vector>

#include "physics/contacts.hpp"

namespace polydem {

class WorkSplit {
public:
  enum Phase { kPairs = 0, kParticles = 1 };

  // Makes a new split when the number of parts, particles or pairs changed, when pairs_changed
  // (a new candidate list), or every kInterval calls; else keeps the current one.
  void update(const ContactList& contacts, std::size_t particle_count, int parts,
              bool pairs_changed);

  int parts() const { return static_cast<int>(pairs_.size()) - 1; }
  long first_pair(int t) const { return pairs_[t]; }
  long last_pair(int t) const { return pairs_[t + 1]; }
  long first_particle(int t) const { return bounds_[kParticles][t]; }
  long last_particle(int t) const { return bounds_[kParticles][t + 1]; }
  std::size_t particle_count() const {
    return static_cast<std::size_t>(bounds_[kParticles].back());
  }

  // Time part t took in a phase (called by the thread doing it: one slot per part).
  void add_seconds(Phase phase, int t, double seconds) { seconds_[phase][t] += seconds; }

  static constexpr long kInterval = 100;

private:
  // Particle boundaries of each phase (the pair phase's give the pair ranges).
  std::array<std::vector<long>, 2> bounds_{{{0, 0}, {0, 0}}};
  std::vector<long> pairs_{0, 0};
  std::array<std::vector<double>, 2> seconds_{{{0.0}, {0.0}}};
  long age_ = 0;
};

}  // namespace polydem

#include "sim/work_split.hpp"

#include <algorithm>

namespace polydem {

namespace {
// Relative costs: a particle's update and force sum; a pair whose bounding circles are apart (a
// distance test), a near miss (clipping that finds no overlap, about 500 instructions) and an
// overlap (about 1,300 with the contact law).
constexpr double kParticleCost = 8.0;
constexpr double kPairCost[3] = {1.0, 20.0, 50.0};
}  // namespace

void WorkSplit::update(const ContactList& c, std::size_t particle_count, int parts,
                       bool pairs_changed) {
  const long n = static_cast<long>(particle_count);
  const long npairs = static_cast<long>(c.size());
  const bool same_shape =
      this->parts() == parts && particles_.back() == n && pairs_.back() == npairs;
  if (same_shape && !pairs_changed && ++age_ < kInterval) return;
  age_ = 0;

  // Each part's measured time per unit of estimated cost, when the last split had this shape
  // and every part was timed; limited to a factor of two around the mean against a part
  // that was held up once.
  std::vector<double> rate(static_cast<std::size_t>(std::max(parts, 1)), 1.0);
  const bool timed =
      parts > 1 && this->parts() == parts && particles_.back() == n &&
      std::all_of(seconds_.begin(), seconds_.end(), [](double s) { return s > 0.0; });
  std::vector<double> weight(static_cast<std::size_t>(n), kParticleCost);
  const bool known = c.cost.size() == c.size();
  for (long k = 0; k < npairs; ++k)
    weight[static_cast<std::size_t>(c.pairs[k].i)] += known ? kPairCost[c.cost[k]] : 1.0;
  if (timed) {
    double mean = 0.0;
    for (int t = 0; t < parts; ++t) {
      double w = 0.0;
      for (long i = particles_[t]; i < particles_[t + 1]; ++i) w += weight[i];
      rate[t] = w > 0.0 ? seconds_[t] / w : 0.0;
      mean += rate[t] / parts;
    }
    for (double& r : rate) r = mean > 0.0 ? std::clamp(r / mean, 0.5, 2.0) : 1.0;
  }

  std::vector<long> bounds(static_cast<std::size_t>(parts) + 1, n);
  bounds[0] = 0;
  if (parts > 1) {
    double total = 0.0;
    int old = 0;
    for (long i = 0; i < n; ++i) {
      while (timed && i >= particles_[old + 1]) ++old;
      weight[i] *= rate[timed ? old : 0];
      total += weight[i];
    }
    double sum = 0.0;
    int t = 1;
    for (long i = 0; i < n && t < parts; ++i) {
      sum += weight[i];
      while (t < parts && sum * parts >= total * t) bounds[t++] = i + 1;
    }
  }
  particles_ = bounds;
  pairs_.assign(static_cast<std::size_t>(parts) + 1, npairs);
  pairs_[0] = 0;
  for (int t = 1; t < parts; ++t) {
    // First pair whose first particle is in part t (pairs are sorted by (i, j)).
    const auto it = std::lower_bound(c.pairs.begin(), c.pairs.end(), particles_[t],
                                     [](const PairIndex& p, long i) { return p.i < i; });
    pairs_[t] = it - c.pairs.begin();
  }
  seconds_.assign(static_cast<std::size_t>(parts), 0.0);
}

}  // namespace polydem

#include "sim/work_split.hpp"

#include <algorithm>

namespace polydem {

namespace {

// Relative costs. Pair phase: a pair whose bounding circles are apart (a distance test), a near
// miss (clipping that finds no overlap, about 500 instructions), an overlap (about 1,300 with
// the contact law). Particle phase: a particle's update and outline, and each of its pair
// entries in the force sum.
constexpr double kPairCost[3] = {1.0, 20.0, 50.0};
constexpr double kParticleCost = 8.0;
constexpr double kEntryCost = 1.0;

// Boundaries of `parts` consecutive ranges of equal total weight, the weights first scaled,
// when `old` (the last boundaries) was timed, by each old part's measured time per unit of
// weight, relative to the mean and limited to a factor of two against a part that was held up
// once.
std::vector<long> balance(std::vector<double>& weight, const std::vector<long>& old,
                          const std::vector<double>& seconds, int parts) {
  const long n = static_cast<long>(weight.size());
  std::vector<long> bounds(static_cast<std::size_t>(parts) + 1, n);
  bounds[0] = 0;
  if (parts < 2) return bounds;
  const bool timed = static_cast<int>(old.size()) == parts + 1 && old.back() == n &&
                     std::all_of(seconds.begin(), seconds.end(), [](double s) { return s > 0.0; });
  if (timed) {
    std::vector<double> rate(static_cast<std::size_t>(parts), 0.0);
    double mean = 0.0;
    for (int t = 0; t < parts; ++t) {
      double w = 0.0;
      for (long i = old[t]; i < old[t + 1]; ++i) w += weight[i];
      rate[t] = w > 0.0 ? seconds[t] / w : 0.0;
      mean += rate[t] / parts;
    }
    for (int t = 0; t < parts; ++t) {
      const double r = mean > 0.0 ? std::clamp(rate[t] / mean, 0.5, 2.0) : 1.0;
      for (long i = old[t]; i < old[t + 1]; ++i) weight[i] *= r;
    }
  }
  double total = 0.0;
  for (double w : weight) total += w;
  double sum = 0.0;
  int t = 1;
  for (long i = 0; i < n && t < parts; ++i) {
    sum += weight[i];
    while (t < parts && sum * parts >= total * t) bounds[t++] = i + 1;
  }
  return bounds;
}

}  // namespace

void WorkSplit::update(const ContactList& c, std::size_t particle_count, int parts,
                       bool pairs_changed) {
  const long n = static_cast<long>(particle_count);
  const long npairs = static_cast<long>(c.size());
  const bool same_shape =
      this->parts() == parts && bounds_[kParticles].back() == n && pairs_.back() == npairs;
  if (same_shape && !pairs_changed && ++age_ < kInterval) return;
  age_ = 0;

  const bool known = c.cost.size() == c.size();
  std::vector<double> pair_weight(static_cast<std::size_t>(n), 0.0);
  for (long k = 0; k < npairs; ++k)
    pair_weight[static_cast<std::size_t>(c.pairs[k].i)] += known ? kPairCost[c.cost[k]] : 1.0;
  std::vector<double> particle_weight(static_cast<std::size_t>(n), kParticleCost);
  if (c.particle_begin.size() == particle_count + 1)
    for (long i = 0; i < n; ++i)
      particle_weight[i] += kEntryCost * (c.particle_begin[i + 1] - c.particle_begin[i]);

  const bool comparable = this->parts() == parts && bounds_[kParticles].back() == n;
  const std::vector<double> none;
  bounds_[kPairs] =
      balance(pair_weight, bounds_[kPairs], comparable ? seconds_[kPairs] : none, parts);
  bounds_[kParticles] = balance(particle_weight, bounds_[kParticles],
                                comparable ? seconds_[kParticles] : none, parts);

  pairs_.assign(static_cast<std::size_t>(parts) + 1, npairs);
  pairs_[0] = 0;
  for (int t = 1; t < parts; ++t) {
    // First pair whose first particle is in the pair phase's part t.
    const long first = bounds_[kPairs][t];
    const auto it = std::lower_bound(c.pairs.begin(), c.pairs.end(), first,
                                     [](const PairIndex& p, long i) { return p.i < i; });
    pairs_[t] = it - c.pairs.begin();
  }
  for (auto& s : seconds_) s.assign(static_cast<std::size_t>(parts), 0.0);
}

}  // namespace polydem

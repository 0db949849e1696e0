// The storage sort of the particles (`atom_modify sort`), Simulation::sort_particles.
#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/simulation.hpp"

namespace polydem {

// The storage order follows rows of bins along the longer side of the particles' bounding box,
// so that a static split of the particle range gives each thread a band of the sample, and the
// data it writes in the update is the data it reads in the contact loop. Ties go by id: the
// order is a function of the state alone.
void Simulation::sort_particles() {
  complete_force_terms();
  const std::size_t n = particles_.size();
  if (n < 2) return;
  Vec2 lo = particles_.position[0], hi = lo;
  double rmax = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 x = particles_.position[i];
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y)};
    rmax = std::max(rmax, particles_.radius[i]);
  }
  const double bin = sort_bin_ > 0.0 ? sort_bin_ : 2.0 * rmax;
  if (!(bin > 0.0)) return;
  const bool rows_along_x = (hi.y - lo.y) >= (hi.x - lo.x);  // rows across the longer side
  const auto cell = [&](double v, double origin) {
    // Limited so that a tiny bin cannot overflow the key (row * per_row + column).
    return static_cast<long>(std::min(std::floor((v - origin) / bin), 1.0e9));
  };
  const long per_row = (rows_along_x ? cell(hi.x, lo.x) : cell(hi.y, lo.y)) + 1;
  std::vector<long> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 x = particles_.position[i];
    key[i] = rows_along_x ? cell(x.y, lo.y) * per_row + cell(x.x, lo.x)
                          : cell(x.x, lo.x) * per_row + cell(x.y, lo.y);
  }
  std::vector<int> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = static_cast<int>(k);
  const std::vector<int>& id = particles_.id;
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return key[a] < key[b] || (key[a] == key[b] && id[a] < id[b]); });
  bool identity = true;
  for (std::size_t k = 0; k < n && identity; ++k) identity = order[k] == static_cast<int>(k);
  if (identity) return;

  std::vector<int> new_index(n);
  for (std::size_t k = 0; k < n; ++k)
    new_index[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
  particles_.permute(order);
  Boundary& box = *boundary_;
  if (!box.tangential.empty()) {
    box.tangential.resize(kWallCount * n, 0.0);
    std::vector<double> moved(box.tangential.size());
    for (std::size_t k = 0; k < n; ++k)
      for (int s = 0; s < kWallCount; ++s)
        moved[kWallCount * k + s] = box.tangential[kWallCount * order[k] + s];
    box.tangential.swap(moved);
  }
  contacts_.renumber(new_index);
  for (const auto& term : forces_) term->permute(order);
  // The force terms' forces of the last evaluation follow their particles (for measurements
  // until the next evaluation).
  for (int k = 0; k < 2; ++k) {
    if (term_force_[k].size() != n) continue;
    std::vector<Vec2> force(n);
    std::vector<double> torque(n);
    for (std::size_t j = 0; j < n; ++j) {
      force[j] = term_force_[k][order[j]];
      torque[j] = term_torque_[k][order[j]];
    }
    term_force_[k].swap(force);
    term_torque_[k].swap(torque);
  }
  // The wall contacts of the last evaluation (for measurements until the next one), renamed
  // and put back in particle order.
  for (WallContact& w : box.touching) w.particle = new_index[static_cast<std::size_t>(w.particle)];
  std::stable_sort(
      box.touching.begin(), box.touching.end(),
      [](const WallContact& a, const WallContact& b) { return a.particle < b.particle; });
  grid_.invalidate();
}

}  // namespace polydem

// The critical step of the contacts as they are (manual/physics.md, Time step): a Gershgorin
// bound on the largest eigenvalue of M^-1/2 K M^-1/2 over every grain's (x, y, theta), K the
// stiffness of the last evaluation's touching contacts (pairs and walls), normal and tangential.
// Reported beside the single-contact estimate (thermo `dtmulti`); the automatic step does not
// use it.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "sim/simulation.hpp"

namespace polydem {

namespace {

// One contact's direction d (the normal or the tangent) at point c, seen by grain i: the
// scaled row h = M^-1/2 g of g = (d, (c - x_i) x d), the generalised direction of the contact's
// displacement.
std::array<double, 3> scaled_direction(const Particles& p, std::size_t i, Vec2 d, Vec2 c) {
  const double root_m = std::sqrt(p.mass[i]), root_i = std::sqrt(p.inertia[i]);
  return {d.x / root_m, d.y / root_m, cross(c - p.position[i], d) / root_i};
}

double norm1(const std::array<double, 3>& h) {
  return std::fabs(h[0]) + std::fabs(h[1]) + std::fabs(h[2]);
}

// Row sums of |A| for A = sum k h h^T: grain i's rows gain k |h_i,r| (|h_i|_1 + |h_j|_1).
void add_rows(std::array<double, 3>& rows, double k, const std::array<double, 3>& own,
              double coupling) {
  for (int r = 0; r < 3; ++r) rows[r] += k * std::fabs(own[r]) * coupling;
}

}  // namespace

double Simulation::multi_contact_timestep() const {
  const Particles& p = particles_;
  std::vector<std::array<double, 3>> rows(p.size(), {0.0, 0.0, 0.0});
  const ContactList& c = contacts_;
  for (std::size_t k = 0; k < c.size() && c.touching.size() == c.size(); ++k) {
    if (!c.touching[k]) continue;
    const std::size_t i = c.pairs[k].i, j = c.pairs[k].j;
    const PairProperties& props = pair_table_.get(p.material[i], p.material[j]);
    const double chord = c.depth[k] > 0.0 ? c.overlap_area[k] / c.depth[k] : 0.0;
    double kn = props.kn;  // the law's nominal stiffness (physics/contact_law.hpp)
    if (contact_.normal == NormalLaw::Area) kn = props.kn * chord;
    if (contact_.normal == NormalLaw::Energy) {
      const double length = std::min(mean_edge_length(p.outline(i), p.vertex_count(i)),
                                     mean_edge_length(p.outline(j), p.vertex_count(j)));
      kn = props.kn * (chord / length) * (chord / length);
    }
    const Vec2 n = c.normal[k];
    for (const auto& [stiffness, d] : {std::pair{kn, n}, std::pair{props.ks, perp(n)}}) {
      const auto hi = scaled_direction(p, i, d, c.point[k]);
      const auto hj = scaled_direction(p, j, d, c.point[k]);
      const double coupling = norm1(hi) + norm1(hj);
      add_rows(rows[i], stiffness, hi, coupling);
      add_rows(rows[j], stiffness, hj, coupling);
    }
  }
  if (walls_) {
    for (const WallContact& w : walls_->touching) {
      const std::size_t i = static_cast<std::size_t>(w.particle);
      const Material& m = materials_[p.material[i]];
      const double kn = walls_->kn >= 0.0 ? walls_->kn : m.kn;
      const double ks = walls_->ks >= 0.0 ? walls_->ks : m.ks;
      const Vec2 n = -Walls::inward_normal(w.side);
      double normal = kn;  // the area and energy laws: as for a face contact 2 r wide
      if (contact_.normal != NormalLaw::Depth)
        normal = effective_normal_stiffness(contact_, kn, 2.0 * p.radius[i]);
      for (const auto& [stiffness, d] : {std::pair{normal, n}, std::pair{ks, perp(n)}}) {
        const auto h = scaled_direction(p, i, d, w.point);
        add_rows(rows[i], stiffness, h, norm1(h));
      }
    }
  }
  double largest = 0.0;
  for (const auto& r : rows) largest = std::max({largest, r[0], r[1], r[2]});
  return largest > 0.0 ? 2.0 / std::sqrt(largest) : 0.0;
}

}  // namespace polydem

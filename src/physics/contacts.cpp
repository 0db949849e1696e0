#include "physics/contacts.hpp"

#include <algorithm>

#include "core/overlap.hpp"
#include "core/separation.hpp"

namespace polydem {

std::size_t ContactList::touching_count() const {
  return static_cast<std::size_t>(std::count(touching.begin(), touching.end(), 1));
}

void ContactList::replace_pairs(std::vector<PairIndex>& fresh) {
  std::vector<double> history(fresh.size(), 0.0);
  // New pairs are far apart (cost 0) until evaluated.
  std::vector<std::uint8_t> last_cost(fresh.size(), 0);
  std::vector<SeparatingEdge> last_edge(fresh.size(), kNoSeparatingEdge);
  const bool costs = cost.size() == pairs.size();
  const bool edges = separating_edge.size() == pairs.size();
  // Both lists are sorted by (i, j): one merge pass carries the history (and the cost of the
  // last evaluation, for sharing the work between threads) over.
  std::size_t k = 0;
  for (std::size_t m = 0; m < fresh.size() && k < pairs.size(); ++m) {
    while (k < pairs.size() && pairs[k] < fresh[m]) ++k;
    if (k < pairs.size() && pairs[k] == fresh[m]) {
      history[m] = tangential[k];
      if (costs) last_cost[m] = cost[k];
      if (edges) last_edge[m] = separating_edge[k];
    }
  }
  pairs.swap(fresh);
  tangential.swap(history);
  const std::size_t n = pairs.size();
  touching.assign(n, 0);
  sliding.assign(n, 0);
  force.assign(n, Vec2{});
  point.assign(n, Vec2{});
  normal.assign(n, Vec2{});
  normal_force.assign(n, 0.0);
  overlap_area.assign(n, 0.0);
  depth.assign(n, 0.0);
  cost.swap(last_cost);
  separating_edge.swap(last_edge);
}

void ContactList::renumber(const std::vector<int>& new_index) {
  struct Entry {
    PairIndex pair;
    double tangential;
    std::uint8_t cost;
  };
  const bool costs = cost.size() == pairs.size();
  std::vector<Entry> entries(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    int a = new_index[static_cast<std::size_t>(pairs[k].i)];
    int b = new_index[static_cast<std::size_t>(pairs[k].j)];
    if (a > b) std::swap(a, b);
    entries[k] = {{a, b}, tangential[k], costs ? cost[k] : std::uint8_t{0}};
  }
  std::sort(entries.begin(), entries.end(),
            [](const Entry& x, const Entry& y) { return x.pair < y.pair; });
  std::vector<PairIndex> renamed(entries.size());
  for (std::size_t k = 0; k < entries.size(); ++k) renamed[k] = entries[k].pair;
  pairs.clear();
  tangential.clear();
  replace_pairs(renamed);  // sizes and clears the evaluation arrays
  for (std::size_t k = 0; k < entries.size(); ++k) {
    tangential[k] = entries[k].tangential;
    cost[k] = entries[k].cost;
  }
  particle_begin.clear();
  particle_pairs.clear();
}

void ContactList::clear() { *this = ContactList{}; }

void ContactList::index_by_particle(std::size_t particle_count) {
  particle_begin.assign(particle_count + 1, 0);
  for (const PairIndex& pair : pairs) {
    ++particle_begin[pair.i + 1];
    ++particle_begin[pair.j + 1];
  }
  for (std::size_t i = 0; i < particle_count; ++i) particle_begin[i + 1] += particle_begin[i];
  particle_pairs.resize(2 * pairs.size());
  std::vector<int> fill(particle_begin.begin(), particle_begin.end() - 1);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    particle_pairs[fill[pairs[k].i]++] = static_cast<int>(2 * k);
    particle_pairs[fill[pairs[k].j]++] = static_cast<int>(2 * k + 1);
  }
}

void PairTable::build(const std::vector<Material>& materials) {
  count_ = static_cast<int>(materials.size());
  table_.resize(static_cast<std::size_t>(count_) * count_);
  for (int a = 0; a < count_; ++a)
    for (int b = 0; b < count_; ++b)
      table_[a * count_ + b] = pair_properties(materials[a], materials[b]);
}

void evaluate_pairs(const Particles& p, const PairTable& props, const ContactSettings& settings,
                    const VelocityField& field, double dt, bool update_history, ContactList& c,
                    long first, long last, PairForceStats& result) {
  PairForceStats stats = result;  // a local, kept in registers through the loop
  const bool relative_dashpot =
      settings.damping == Damping::Viscous && settings.frame == DampingFrame::Relative;
  const bool energy_law = settings.normal == NormalLaw::Energy;
  // What the contact law reads of the overlap beyond area, centroid, normal and chord.
  const unsigned parts =
      (energy_law ? kChordMidpoint : 0u) |
      (settings.damping == Damping::Viscous && settings.dashpot == DashpotStiffness::Contact
           ? kNormalExtent
           : 0u);
  SeparatingEdge* edges = c.separating_edge.size() == c.size() ? c.separating_edge.data() : nullptr;
  for (long k = first; k < last; ++k) {
    const int i = c.pairs[k].i;
    const int j = c.pairs[k].j;
    const double reach = p.radius[i] + p.radius[j];
    Overlap ov;
    const bool near = norm2(p.position[j] - p.position[i]) < reach * reach;
    bool overlap = false;
    if (near) {
      // The edge that kept the pair apart last step, if it still does; else the full geometry,
      // and the edge that separates the pair for the next step.
      const Vec2* a = p.outline(i);
      const Vec2* b = p.outline(j);
      const int na = p.vertex_count(i), nb = p.vertex_count(j);
      SeparatingEdge scratch = kNoSeparatingEdge;  // a list not sized by replace_pairs
      SeparatingEdge& edge = edges != nullptr ? edges[k] : scratch;
      if (!separated_by(a, na, b, nb, edge)) {
        overlap = polygon_overlap(a, na, b, nb, ov, parts);
        edge = overlap ? kNoSeparatingEdge : find_separating_edge(a, na, b, nb);
      }
    }
    if (!overlap) {
      c.cost[k] = near ? 1 : 0;
      c.touching[k] = 0;
      c.sliding[k] = 0;
      if (update_history) c.tangential[k] = 0.0;  // history ends when the contact opens
      c.force[k] = Vec2{};
      c.normal_force[k] = 0.0;
      c.overlap_area[k] = 0.0;
      c.depth[k] = 0.0;
      continue;
    }
    const BodyMotion a{p.position[i], p.velocity[i], p.omega[i]};
    const BodyMotion b{p.position[j], p.velocity[j], p.omega[j]};
    const double m_eff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
    const Vec2 field_relative =
        relative_dashpot ? field.difference(p.position[i], p.position[j]) : Vec2{};
    PairProperties pair = props.get(p.material[i], p.material[j]);
    if (energy_law)
      pair.reference_length = std::min(mean_edge_length(p.outline(i), p.vertex_count(i)),
                                       mean_edge_length(p.outline(j), p.vertex_count(j)));
    const ContactResult r =
        contact_force(ov, a, b, pair, settings, m_eff, c.tangential[k], dt, field_relative);
    const double depth = ov.chord > 0.0 ? ov.area / ov.chord : 0.0;
    c.cost[k] = 2;
    c.touching[k] = 1;
    c.sliding[k] = r.sliding ? 1 : 0;
    if (update_history) c.tangential[k] = r.tangential_force;
    c.force[k] = r.force_on_a;
    c.point[k] = r.point;
    c.normal[k] = ov.normal;
    c.normal_force[k] = r.normal_force;
    c.overlap_area[k] = ov.area;
    c.depth[k] = depth;
    const double ratio = depth / std::min(p.radius[i], p.radius[j]);
    if (ratio > stats.max_depth_ratio) {
      stats.max_depth_ratio = ratio;
      stats.worst_pair = static_cast<int>(k);
    }
  }
  result = stats;
}

}  // namespace polydem

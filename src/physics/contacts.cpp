#include "physics/contacts.hpp"

#include <algorithm>

#include "util/parallel.hpp"

namespace polydem {

std::size_t ContactList::touching_count() const {
  return static_cast<std::size_t>(std::count(touching.begin(), touching.end(), 1));
}

void ContactList::replace_pairs(std::vector<PairIndex>& fresh) {
  std::vector<double> history(fresh.size(), 0.0);
  // Both lists are sorted by (i, j): one merge pass carries the history over.
  std::size_t k = 0;
  for (std::size_t m = 0; m < fresh.size() && k < pairs.size(); ++m) {
    while (k < pairs.size() && pairs[k] < fresh[m]) ++k;
    if (k < pairs.size() && pairs[k] == fresh[m]) history[m] = tangential[k];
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

PairForceStats compute_pair_forces(Particles& p, const PairTable& props,
                                   const ContactSettings& settings, double dt, bool update_history,
                                   ContactList& c) {
  const long n = static_cast<long>(c.size());
#pragma omp parallel for schedule(static) if (n > kParallelThreshold)
  for (long k = 0; k < n; ++k) {
    const int i = c.pairs[k].i;
    const int j = c.pairs[k].j;
    const double reach = p.radius[i] + p.radius[j];
    Overlap ov;
    if (norm2(p.position[j] - p.position[i]) >= reach * reach ||
        !polygon_overlap(p.outline(i), p.vertex_count(i), p.outline(j), p.vertex_count(j), ov)) {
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
    const ContactResult r = contact_force(ov, a, b, props.get(p.material[i], p.material[j]),
                                          settings, m_eff, c.tangential[k], dt);
    c.touching[k] = 1;
    c.sliding[k] = r.sliding ? 1 : 0;
    if (update_history) c.tangential[k] = r.tangential_force;
    c.force[k] = r.force_on_a;
    c.point[k] = ov.centroid;
    c.normal[k] = ov.normal;
    c.normal_force[k] = r.normal_force;
    c.overlap_area[k] = ov.area;
    c.depth[k] = ov.chord > 0.0 ? ov.area / ov.chord : 0.0;
  }

  // Sum per particle, in parallel: each particle adds its pairs' forces in ascending pair
  // order, exactly the operations and order of a serial loop over the pairs, so the result does
  // not depend on the number of threads.
  const long np = static_cast<long>(p.size());
  if (c.particle_begin.size() != p.size() + 1) c.index_by_particle(p.size());
#pragma omp parallel for schedule(static) if (np > kParallelThreshold)
  for (long i = 0; i < np; ++i) {
    Vec2 force = p.force[i];
    double torque = p.torque[i];
    const Vec2 x = p.position[i];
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
    p.force[i] = force;
    p.torque[i] = torque;
  }

  PairForceStats stats;
  for (long k = 0; k < n; ++k) {
    if (!c.touching[k]) continue;
    const double ratio =
        c.depth[k] / std::min(p.radius[c.pairs[k].i], p.radius[c.pairs[k].j]);
    if (ratio > stats.max_depth_ratio) {
      stats.max_depth_ratio = ratio;
      stats.worst_pair = static_cast<int>(k);
    }
  }
  return stats;
}

}  // namespace polydem

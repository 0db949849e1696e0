#include "analysis/soil.hpp"

#include <algorithm>
#include <cmath>

#include "boundary/servo.hpp"
#include "core/overlap.hpp"
#include "fluid/drainage.hpp"
#include "sim/pore_pressure.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem {

namespace {

// Adds -f (x) r of one contact (f the force on the particle, r its arm from the centroid).
void add_term(double sum[2][2], Vec2 f, Vec2 r) {
  sum[0][0] -= f.x * r.x;
  sum[0][1] -= f.x * r.y;
  sum[1][0] -= f.y * r.x;
  sum[1][1] -= f.y * r.y;
}

// The wall contact forces on the particles, as the last force evaluation found them.
void add_wall_terms(const Simulation& sim, double sum[2][2]) {
  for (const WallContact& c : sim.boundary().touching)
    add_term(sum, c.force, c.point - sim.particles().position[c.particle]);
}

}  // namespace

Stress2 love_weber_stress(const Simulation& sim) {
  require_box(sim, "the Love-Weber stress");
  double sum[2][2] = {{0, 0}, {0, 0}};
  const ContactList& c = sim.contacts();
  const Particles& p = sim.particles();
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.touching[k]) continue;
    const PairIndex pr = c.pairs[k];
    add_term(sum, c.force[k], p.position[pr.j] - p.position[pr.i]);
  }
  add_wall_terms(sim, sum);
  const double volume = sim.boundary().area() * sim.thickness();
  Stress2 s;
  if (!(volume > 0.0)) return s;
  s.xx = sum[0][0] / volume;
  s.yy = sum[1][1] / volume;
  s.xy = 0.5 * (sum[0][1] + sum[1][0]) / volume;
  return s;
}

Stress2 dynamic_stress(const Simulation& sim) {
  require_box(sim, "the dynamic stress");
  const Particles& p = sim.particles();
  const Vec2 centre = sim.boundary().imposed_field().centre;
  double sum[2][2] = {{0, 0}, {0, 0}};
  // The net force of each particle (contacts and every force term): what inertia and damping
  // balance.
  for (std::size_t i = 0; i < p.size(); ++i) add_term(sum, p.force[i], p.position[i] - centre);
  const double volume = sim.boundary().area() * sim.thickness();
  Stress2 s;
  if (!(volume > 0.0)) return s;
  s.xx = sum[0][0] / volume;
  s.yy = sum[1][1] / volume;
  s.xy = 0.5 * (sum[0][1] + sum[1][0]) / volume;
  return s;
}

Stress2 force_term_stress(const Simulation& sim) {
  require_box(sim, "the force terms' stress");
  const Particles& p = sim.particles();
  const Vec2 centre = sim.boundary().imposed_field().centre;
  double sum[2][2] = {{0, 0}, {0, 0}};
  for (std::size_t i = 0; i < p.size(); ++i)
    add_term(sum, sim.term_force_on(i), p.position[i] - centre);
  const double volume = sim.boundary().area() * sim.thickness();
  Stress2 s;
  if (!(volume > 0.0)) return s;
  // add_term sums -T (x) r: the moment's sign is the other one.
  const Boundary& box = sim.boundary();
  const double t = sim.thickness();
  s.xx = -sum[0][0] / volume + (pair_total_stress(box, kPairX, t) - pair_stress(box, kPairX, t));
  s.yy = -sum[1][1] / volume + (pair_total_stress(box, kPairY, t) - pair_stress(box, kPairY, t));
  s.xy = -0.5 * (sum[0][1] + sum[1][0]) / volume;
  return s;
}

Stress2 total_boundary_stress(const Simulation& sim) {
  require_box(sim, "the total stress");
  Stress2 s;
  s.xx = pair_total_stress(sim.boundary(), kPairX, sim.thickness());
  s.yy = pair_total_stress(sim.boundary(), kPairY, sim.thickness());
  return s;
}

double dynamic_stress_ratio(const Simulation& sim) {
  const double p = mean_stress(love_weber_stress(sim));
  if (!(p > 0.0)) return 0.0;
  const Stress2 d = dynamic_stress(sim);
  return std::sqrt(0.5 * (d.xx * d.xx + d.yy * d.yy + 2.0 * d.xy * d.xy)) / p;
}

Stress2 boundary_stress(const Simulation& sim) {
  require_box(sim, "the boundary stress");
  Stress2 s;
  s.xx = pair_stress(sim.boundary(), kPairX, sim.thickness());
  s.yy = pair_stress(sim.boundary(), kPairY, sim.thickness());
  return s;
}

double mean_stress(const Stress2& s) { return 0.5 * (s.xx + s.yy); }

double particle_mean_stress(const Simulation& sim) { return mean_stress(love_weber_stress(sim)); }

double deviator_stress(const Stress2& s) {
  const PrincipalStresses ps = principal_stresses(s);
  return ps.s1 - ps.s3;
}

PrincipalStresses principal_stresses(const Stress2& s) {
  const double centre = 0.5 * (s.xx + s.yy);
  const double radius = std::hypot(0.5 * (s.xx - s.yy), s.xy);
  return {centre + radius, centre - radius};
}

double void_ratio(const Simulation& sim) {
  require_box(sim, "the void ratio");
  const double as = solid_area(sim);
  if (!(as > 0.0)) throw Error("the void ratio needs particles");
  return (sim.boundary().area() - as) / as;
}

LabStrains lab_strains(const Simulation& sim) {
  const Laboratory& lab = sim.lab();
  LabStrains e;
  if (!lab.sheared || !sim.boundary().present()) return e;
  e.axial = shear_axial_strain(sim);  // the strain the shear stage stops at
  e.lateral = (lab.width0 - sim.boundary().width()) / lab.width0;
  e.volumetric = (lab.area0 - sim.boundary().area()) / lab.area0;
  return e;
}

double fabric_anisotropy(const std::vector<Vec2>& normals) {
  if (normals.empty()) return 0.0;
  double f11 = 0.0, f22 = 0.0, f12 = 0.0;
  for (const Vec2& n0 : normals) {
    const double len = norm(n0);
    if (!(len > 0.0)) continue;
    const Vec2 n = n0 * (1.0 / len);
    f11 += n.x * n.x;
    f22 += n.y * n.y;
    f12 += n.x * n.y;
  }
  const double count = static_cast<double>(normals.size());
  f11 /= count;
  f22 /= count;
  f12 /= count;
  return 2.0 * std::sqrt((f11 - f22) * (f11 - f22) + 4.0 * f12 * f12);
}

double contact_fabric_anisotropy(const Simulation& sim) {
  std::vector<Vec2> normals;
  const ContactList& c = sim.contacts();
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.touching[k]) normals.push_back(c.normal[k]);
  return fabric_anisotropy(normals);
}

double inertial_number(const Simulation& sim) {
  // The rate in force: R, or less under the shear's inertial cap; 0 when no shear runs.
  const double rate = axial_rate_in_force(sim);
  if (rate == 0.0 || !sim.boundary().present() || sim.particles().empty()) return 0.0;
  const double p = particle_mean_stress(sim);
  if (!(p > 0.0)) return 0.0;
  // The rate's magnitude: negative in extension.
  return std::fabs(rate) * mean_particle_size(sim) * std::sqrt(grain_density(sim) / p);
}

double excess_pore_pressure(const Simulation& sim) {
  if (const PorePressure* water = sim.find_force<PorePressure>()) {
    const PoreNetwork& net = water->network();
    return net.mean_pressure() - net.settings().u0;
  }
  const Laboratory& lab = sim.lab();
  if (!lab.sheared || lab.shear_drainage != Drainage::ConstantVolume || !sim.boundary().present())
    return 0.0;
  return lab.lateral_stress0 - pair_stress(sim.boundary(), kPairX, sim.thickness());
}

PoreWaterReading pore_water(const Simulation& sim) {
  PoreWaterReading r;
  const PorePressure* water = sim.find_force<PorePressure>();
  if (!water) {
    // Constant volume with cavitation: the volume beyond A0 is vapour.
    const Laboratory& lab = sim.lab();
    if (lab.sheared && lab.shear_drainage == Drainage::ConstantVolume && lab.cylinder.cavitates() &&
        sim.boundary().present()) {
      // Round-off of the held area (1e-16 of it) is no vapour.
      const double beyond = sim.boundary().area() - lab.area0;
      if (beyond > 1e-12 * lab.area0) r.vapour = sim.thickness() * beyond;
    }
    return r;
  }
  const PoreNetwork& net = water->network();
  const double u0 = net.settings().u0;
  r.umin = net.min_pressure() - u0;
  r.umax = net.max_pressure() - u0;
  r.pores = static_cast<double>(net.pore_count());
  r.water = net.water();
  for (double q : net.drain_flow()) r.drain_flow += q;
  r.vapour = net.vapour_volume();
  if (net.pore_count() > 0)
    r.cavitated_fraction = static_cast<double>(net.cavitated_pores()) / net.pore_count();
  return r;
}

double equalisation_time(const Simulation& sim) {
  const PorePressure* water = sim.find_force<PorePressure>();
  if (!water) return 0.0;
  const double t = slowest_equalisation(water->network(), sim.particles(), sim.walls()).time();
  return std::isfinite(t) ? t : 0.0;
}

double drainage_number(const Simulation& sim) {
  return polydem::drainage_number(equalisation_time(sim), axial_rate_in_force(sim));
}

double flow_pressure(const Simulation& sim) {
  const PorePressure* water = sim.find_force<PorePressure>();
  if (!water) return 0.0;
  return polydem::flow_pressure(equalisation_time(sim), water->network().settings().kw,
                                axial_rate_in_force(sim));
}

double pore_pressure_spread(const Simulation& sim) {
  const PorePressure* water = sim.find_force<PorePressure>();
  return water ? pressure_spread(water->network()) : 0.0;
}

double total_mean_stress(const Simulation& sim) {
  require_box(sim, "the total stress");
  return 0.5 * (pair_total_stress(sim.boundary(), kPairX, sim.thickness()) +
                pair_total_stress(sim.boundary(), kPairY, sim.thickness()));
}

}  // namespace polydem

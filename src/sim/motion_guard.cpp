#include "sim/motion_guard.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/neighbor_grid.hpp"
#include "core/overlap.hpp"
#include "sim/simulation.hpp"
#include "sim/value_checks.hpp"
#include "util/error.hpp"

namespace polydem {

void check_wall_step(const Simulation& sim, double speed, double dt, const std::string& cause,
                     const std::string& remedy) {
  const double d = mean_particle_size(sim);
  const double travel = std::fabs(speed) * dt;
  if (!(d > 0.0) || travel <= kMaxWallStepFraction * d) return;
  std::ostringstream os;
  os << cause << " moves a wall " << value_text(travel) << " m per time step ("
     << value_text(std::fabs(speed)) << " m/s with the time step " << dt << " s), more than "
     << kMaxWallStepFraction << " of the mean particle size " << d << " m: lower " << remedy
     << " or the time step";
  throw Error(os.str());
}

void check_boundary_apart(const Boundary& box, long step) {
  if (!box.present()) return;
  const double width = box.width();
  const double height = box.height();
  if (width > 0.0 && height > 0.0 && std::isfinite(width) && std::isfinite(height)) return;
  std::ostringstream os;
  os << "step " << step << ": the walls no longer make a box (width " << value_text(width)
     << " m, height " << value_text(height)
     << " m): a wall moved too far in one step; lower the shear rate, the servo's vmax or the "
        "time step";
  throw Error(os.str());
}

namespace {

struct Deepest {
  double ratio = 0.0;
  std::size_t i = 0, j = 0;  // particles, storage indices
  int wall = -1;             // or particle i and this wall
};

Deepest deepest_pair(const Simulation& sim) {
  const Particles& p = sim.particles();
  // The candidate pairs of the step loop while they are still valid, else a fresh list.
  std::vector<PairIndex> fresh;
  const bool current = sim.grid().valid_for(p) && !sim.grid().moved_beyond_skin(p, 0, p.size()) &&
                       sim.contacts().pairs.size() == sim.contacts().tangential.size();
  if (!current) NeighborGrid().build(p, fresh);
  const std::vector<PairIndex>& pairs = current ? sim.contacts().pairs : fresh;
  Deepest worst;
  for (const PairIndex& pair : pairs) {
    const double reach = p.radius[pair.i] + p.radius[pair.j];
    Overlap ov;
    if (!(norm2(p.position[pair.j] - p.position[pair.i]) < reach * reach) ||
        !polygon_overlap(p.outline(pair.i), p.vertex_count(pair.i), p.outline(pair.j),
                         p.vertex_count(pair.j), ov) ||
        !(ov.chord > 0.0))
      continue;
    const double ratio = ov.area / ov.chord / std::min(p.radius[pair.i], p.radius[pair.j]);
    if (ratio > worst.ratio)
      worst = {ratio, static_cast<std::size_t>(pair.i), static_cast<std::size_t>(pair.j), -1};
  }
  return worst;
}

// Through the box's own contacts (their stats find the deepest, the first on a tie); the forces
// they compute are dropped and no history changes.
Deepest deepest_wall(const Simulation& sim) {
  const Particles& p = sim.particles();
  const Boundary& box = sim.boundary();
  Deepest worst;
  if (!box.present()) return worst;
  const VelocityField field = box.imposed_field();
  const double dt = sim.timestep();
  WallForceStats stats;
  std::vector<WallContact> dropped;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!box.within_reach(p.position[i], p.radius[i])) continue;
    double history[kWallCount] = {};
    if (box.tangential.size() == kWallCount * p.size())
      std::copy_n(box.tangential.begin() + kWallCount * i, kWallCount, history);
    Vec2 force;
    double torque = 0.0;
    box.particle_contacts(p, i, sim.materials(), sim.contact(), field, dt, false, history, force,
                          torque, dropped, stats);
    dropped.clear();
  }
  if (stats.worst_particle >= 0) {
    const auto i = static_cast<std::size_t>(stats.worst_particle);
    worst = {stats.max_depth_ratio, i, i, stats.worst_wall};
  }
  return worst;
}

}  // namespace

void check_final_overlaps(const Simulation& sim) {
  if (sim.particles().empty()) return;
  const Deepest pair = deepest_pair(sim);
  const Deepest wall = deepest_wall(sim);
  const Deepest& worst = pair.ratio >= wall.ratio ? pair : wall;
  if (!(worst.ratio > sim.max_depth_ratio_allowed())) return;
  const Particles& p = sim.particles();
  std::ostringstream os;
  os << "step " << sim.step() << ": overlap too deep (depth " << worst.ratio
     << " of the particle radius) between ";
  if (worst.wall < 0)
    os << "particles " << p.id[worst.i] << " and " << p.id[worst.j];
  else
    os << "particle " << p.id[worst.i] << " and the " << wall_name(worst.wall) << " wall";
  os << ": the time step is too large, the stiffness too low for the load, or a wall moves too "
        "fast";
  throw Error(os.str());
}

void UnstableStepGuard::reset() {
  filled_ = 0;
  next_ = 0;
}

double contact_elastic_energy(const Simulation& sim) {
  const ContactList& c = sim.contacts();
  if (c.touching.size() != c.size()) return 0.0;  // no force evaluation yet
  double energy = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.touching[k]) energy += 0.5 * std::fabs(c.normal_force[k]) * c.depth[k];
  return energy;
}

void UnstableStepGuard::observe(const Simulation& sim, long reversed, double reversed_energy) {
  counts_[next_] = reversed;
  energies_[next_] = reversed_energy;
  next_ = (next_ + 1) % kWindow;
  if (filled_ < kWindow) ++filled_;
  if (filled_ < kWindow) return;
  long count = 0;
  for (long n : counts_) count += n;
  const double grains = static_cast<double>(sim.particles().size());
  const double mean_count = static_cast<double>(count) / kWindow;
  if (!(mean_count > kGrainFraction * grains)) return;
  double energy = 0.0;
  for (double e : energies_) energy += e;
  energy /= kWindow;
  const double elastic = contact_elastic_energy(sim);
  if (!(energy > kEnergyFloor * elastic)) return;
  const double dt = sim.timestep();
  const double multi = sim.multi_contact_timestep();
  std::ostringstream os;
  os << "step " << sim.step() << ": the time step is unstable: over the last " << kWindow
     << " steps the kicks reversed and grew the motion of " << value_text(mean_count) << " of "
     << sim.particles().size() << " grains on average (kinetic energy " << value_text(energy)
     << " J, " << value_text(elastic > 0.0 ? energy / elastic : 0.0)
     << " of the contacts' elastic energy), a mode that flips sign and grows every step";
  if (multi > 0.0)
    os << "; the time step " << dt << " s is " << value_text(dt / multi)
       << " times the multi-contact estimate " << multi << " s (thermo dtmulti)";
  os << ": reduce the time step (timestep auto S with a smaller S, or a fixed step below dtmulti)";
  throw Error(os.str());
}

std::string too_fast_message(const Simulation& sim, std::size_t i) {
  const Particles& p = sim.particles();
  const Vec2 v = p.velocity[i];
  const double dt = sim.timestep();
  const double critical = sim.critical_timestep();
  std::ostringstream os;
  os << "step " << sim.step() << ": particle " << p.id[i] << " moved too far in one step (velocity "
     << value_text(v.x) << " " << value_text(v.y) << " m/s, spin " << value_text(p.omega[i])
     << " rad/s): the run is unstable";
  const double multi = sim.multi_contact_timestep();
  if (critical > 0.0 && dt > critical)
    os << ": the time step " << dt << " s is " << value_text(dt / critical)
       << " times the critical estimate " << critical << " s; reduce the time step";
  else if (multi > 0.0 && dt > multi)
    os << ": the time step " << dt << " s is " << value_text(dt / multi)
       << " times the multi-contact estimate " << multi
       << " s (thermo dtmulti: the contacts together vibrate faster than one); reduce the time "
          "step";
  else
    os << "; the time step " << dt << " s is within its critical estimate " << critical
       << " s, so look first at what drives the grain: a velocity set on it, gravity, a wall's "
          "speed, or a stiffness the estimate does not know (then reduce the time step)";
  return os.str();
}

}  // namespace polydem

#include "sim/laboratory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "sim/pore_pressure.hpp"
#include "sim/simulation.hpp"
#include "sim/value_checks.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace polydem {

namespace {
constexpr double kPi = 3.14159265358979323846;

void require_walls(const Simulation& sim, const char* what) {
  if (!sim.walls.active)
    throw Error(std::string(what) + " needs walls: give `walls box ...` first");
  if (sim.particles.empty()) throw Error(std::string(what) + " needs particles");
}
}  // namespace

const char* drainage_name(Drainage d) {
  switch (d) {
    case Drainage::Drained:
      return "drained";
    case Drainage::ConstantVolume:
      return "undrained constant_volume";
    case Drainage::Cylinder:
      return "undrained cylinder";
  }
  return "?";
}

double mean_particle_size(const Simulation& sim) {
  const Particles& p = sim.particles;
  if (p.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    sum += 2.0 * std::sqrt(sim.shapes[p.shape[i]].area / kPi);
  return sum / static_cast<double>(p.size());
}

double solid_area(const Simulation& sim) {
  double a = 0.0;
  for (std::size_t i = 0; i < sim.particles.size(); ++i)
    a += sim.shapes[sim.particles.shape[i]].area;
  return a;
}

double grain_density(const Simulation& sim) {
  double mass = 0.0;
  for (double m : sim.particles.mass) mass += m;
  const double volume = solid_area(sim) * sim.thickness;
  return volume > 0.0 ? mass / volume : 0.0;
}

double servo_stiffness(const Simulation& sim) {
  double kn = sim.walls.kn;
  if (!(kn > 0.0)) {
    kn = 0.0;
    for (const Material& m : sim.materials) kn = std::max(kn, m.kn);
  }
  return effective_normal_stiffness(sim.contact, kn, mean_particle_size(sim));
}

double servo_max_speed(const Simulation& sim, double max_speed, double dt) {
  if (max_speed > 0.0) return max_speed;
  return kDefaultServoStepFraction * mean_particle_size(sim) / dt;
}

namespace {
ServoSettings make_servo(const Simulation& sim, double alpha, double max_speed) {
  ServoSettings s;
  s.alpha = alpha;
  s.dt = sim.timestep();
  s.kn = servo_stiffness(sim);
  s.dashpots = sim.contact.damping == Damping::Viscous;
  s.max_speed = servo_max_speed(sim, max_speed, s.dt);
  s.thickness = sim.thickness;
  return s;
}
}  // namespace

// ---------------------------------------------------------------- consolidation

ConsolidationStage::ConsolidationStage(ConsolidationOptions options, Measure unbalanced_force_ratio)
    : options_(options), ufr_(std::move(unbalanced_force_ratio)) {
  if (!(options_.pressure > 0.0)) throw Error("the consolidation pressure must be positive");
  if (!(options_.tolerance > 0.0)) throw Error("tol must be positive");
  if (options_.check_every < 1) options_.check_every = 1;
}

void ConsolidationStage::setup(Simulation& sim) {
  require_walls(sim, "consolidate");
  sim.remove_force(PorePressure::kKind);  // consolidation is drained: the pore water goes
  servo_ = make_servo(sim, options_.alpha, options_.max_speed);
  passed_ = 0;
  hold_start_ = -1;
  restarts_ = 0;
  converged_ = false;
}

bool ConsolidationStage::stresses_within_tolerance(const Simulation& sim) const {
  const double t = sim.thickness;
  const double p = options_.pressure;
  for (int pair : {kPairX, kPairY})
    if (std::fabs(pair_stress(sim.walls, pair, t) - p) > options_.tolerance * p) return false;
  return true;
}

void ConsolidationStage::end_of_step(Simulation& sim) {
  // The wall forces are those of this step's force evaluation.
  if (sim.step % options_.check_every == 0) {
    last_ufr_ = ufr_ ? ufr_(sim) : 0.0;
    if (first_ufr_ < 0.0) first_ufr_ = last_ufr_;
    const bool passes = stresses_within_tolerance(sim) && last_ufr_ < options_.ufr_limit;
    if (!passes) {
      passed_ = 0;
      if (holding()) ++restarts_;
      hold_start_ = -1;
    } else if (holding()) {
      converged_ = sim.step - hold_start_ >= options_.hold_steps;
    } else if (++passed_ >= options_.checks_needed) {
      hold_start_ = sim.step;
      converged_ = options_.hold_steps <= 0;
    }
  }
  if (holding() || converged_) {
    sim.walls.velocity.fill(0.0);
    return;
  }
  for (int pair : {kPairX, kPairY}) servo_pair(sim.walls, pair, options_.pressure, servo_);
}

double ConsolidationStage::progress(const Simulation& sim) const {
  if (converged_) return 1.0;
  const double t = sim.thickness;
  const double reached =
      std::min(pair_stress(sim.walls, kPairX, t), pair_stress(sim.walls, kPairY, t));
  const double stress = std::clamp(reached / options_.pressure, 0.0, 1.0);
  // The ratio falls roughly exponentially: progress on a log scale from the first check.
  double settling = 0.0;
  if (last_ufr_ >= 0.0 && first_ufr_ > options_.ufr_limit && last_ufr_ > 0.0)
    settling = std::log(first_ufr_ / last_ufr_) / std::log(first_ufr_ / options_.ufr_limit);
  else if (last_ufr_ >= 0.0 && last_ufr_ < options_.ufr_limit)
    settling = 1.0;
  settling = std::clamp(settling, 0.0, 1.0);
  double hold = 0.0;
  if (holding() && options_.hold_steps > 0)
    hold = std::clamp(static_cast<double>(sim.step - hold_start_) / options_.hold_steps, 0.0, 1.0);
  return 0.5 * stress + 0.3 * settling + 0.2 * hold;
}

std::string ConsolidationStage::report(const Simulation& sim) const {
  std::ostringstream os;
  const double t = sim.thickness;
  // + 0.0: a stress of -0 (no contact on a wall) prints as 0.
  os << "wall stresses x " << pair_stress(sim.walls, kPairX, t) + 0.0 << " Pa, y "
     << pair_stress(sim.walls, kPairY, t) + 0.0 << " Pa (target " << options_.pressure << " Pa +- "
     << options_.tolerance * 100.0 << "%), unbalanced force ratio ";
  if (last_ufr_ >= 0.0)
    os << last_ufr_;
  else
    os << "not checked";
  os << " (limit " << options_.ufr_limit << ")";
  if (converged_ && options_.hold_steps > 0) {
    os << ", held " << options_.hold_steps << " steps with the walls still";
    if (restarts_ > 0) os << " (after " << restarts_ << " failed holds)";
  } else if (!converged_ && restarts_ > 0) {
    os << ", " << restarts_ << " holds failed";
  }
  return os.str();
}

// ---------------------------------------------------------------- shear

ShearStage::ShearStage(ShearOptions options, Measure mean_stress)
    : options_(options), mean_stress_(std::move(mean_stress)) {
  if (!(options_.rate > 0.0)) throw Error("rate must be positive");
  if (!(options_.strain > 0.0) || options_.strain >= 1.0) throw Error("strain must be in (0, 1)");
  if (options_.drainage == Drainage::Drained && !(options_.sigma3 > 0.0))
    throw Error("sigma3 must be positive for a drained shear");
  if (!(options_.max_inertial >= 0.0) || !std::isfinite(options_.max_inertial))
    throw Error("the inertial cap must be 0 (none) or positive and finite (got " +
                value_text(options_.max_inertial) + ")");
  if (options_.max_inertial > 0.0 && !mean_stress_)
    throw Error("the inertial cap needs the particles' mean stress");
}

double ShearStage::capped_rate(const Simulation& sim) {
  if (!(options_.max_inertial > 0.0)) return options_.rate;
  // I = rate d sqrt(rho / p'), as the thermo keyword `inertial` computes it.
  const double p = mean_stress_(sim);
  const double allowed =
      p > 0.0 ? options_.max_inertial / (particle_size_ * std::sqrt(density_ / p)) : 0.0;
  const double floor = kInertialRateFloor * options_.rate;
  const double rate = std::clamp(allowed, floor, options_.rate);  // NaN p: the floor
  ++cap_checks_;
  if (rate < options_.rate) ++capped_checks_;
  if (!(allowed > floor)) ++floor_checks_;
  lowest_rate_ = std::min(lowest_rate_, rate);
  return rate;
}

double shear_axial_strain(const Simulation& sim) {
  const double h0 = sim.lab.height0;
  return h0 > 0.0 ? (h0 - sim.walls.height()) / h0 : 0.0;
}

ShearOptions resume_options(const Simulation& sim, double strain) {
  const Laboratory& lab = sim.lab;
  const bool ended = !lab.shearing && lab.sheared && lab.shear_end_height > 0.0;
  if (!lab.shearing && !ended)
    throw Error(
        "no shear to resume: the state was not saved during a shear (write it with "
        "`restart N FILE` while `shear` runs) and no shear has ended in it");
  if (ended && !(strain > 0.0))
    throw Error(
        "the shear ended at its target strain: give `shear resume strain S` to continue "
        "it to a larger axial strain S");
  ShearOptions options;
  options.rate = lab.shear_rate;
  options.strain = lab.shear_strain;
  options.drainage = lab.shear_drainage;
  options.sigma3 = lab.sigma3;
  options.max_speed = lab.shear_max_speed;
  options.max_inertial = lab.shear_max_inertial;
  options.resume = true;
  options.resume_ended = ended;
  if (strain > 0.0) {
    if (!sim.walls.active) throw Error("shear resume: no walls");
    const double reached = shear_axial_strain(sim);
    if (!(strain < 1.0))
      throw Error("shear resume: strain must be below 1 (got " + value_text(strain) + ")");
    if (!(strain > reached))
      throw Error("shear resume: the shear is already at axial strain " + value_text(reached) +
                  ", not below " + value_text(strain));
    if (ended &&
        (sim.walls.height() != lab.shear_end_height || sim.walls.width() != lab.shear_end_width))
      throw Error(
          "shear resume: the walls have moved since the shear ended (consolidate moves "
          "them): start a new shear with `shear axial ...`");
    options.strain = strain;
  }
  return options;
}

void ShearStage::setup(Simulation& sim) {
  require_walls(sim, "shear");
  servo_ = make_servo(sim, options_.alpha, options_.max_speed);
  servo_.integral_steps = kShearServoIntegralSteps;
  // d and rho of the inertial number: the grains' size and density do not change in a shear.
  particle_size_ = mean_particle_size(sim);
  density_ = grain_density(sim);
  lowest_rate_ = options_.rate;
  cap_checks_ = capped_checks_ = floor_checks_ = 0;
  Laboratory& lab = sim.lab;
  if (options_.resume) {
    // The saved wall velocities are the ones the interrupted run set at the end of its last
    // step (for a shear that had ended, the ones its last step set before the walls stopped,
    // put back by prepare_shear): keep them, so that the continuation is bit-identical.
    lab.shearing = true;
    lab.shear_strain = options_.strain;
    lab.shear_end_height = lab.shear_end_width = 0.0;
    // The rate in force is state (the cap's last check): the saved one goes on.
    return;
  }
  // The cylinder method holds the total lateral stress of the start: a sample that does not
  // press on its lateral walls (never consolidated, grains apart) has none to hold, and would
  // shear as loose grains in water at p = q = 0.
  const double lateral_contact_stress = pair_stress(sim.walls, kPairX, sim.thickness);
  if (options_.drainage == Drainage::Cylinder && !(lateral_contact_stress > 0.0)) {
    sim.remove_force(PorePressure::kKind);  // a refused shear leaves no pore network behind
    throw Error("an undrained cylinder shear needs a sample that presses on its lateral walls "
                "(their contact stress is " +
                value_text(lateral_contact_stress == 0.0 ? 0.0 : lateral_contact_stress) +
                " Pa): consolidate it first (consolidate P), or read the restart of a "
                "consolidated sample");
  }
  lab.sheared = true;
  lab.shearing = true;
  lab.shear_drainage = options_.drainage;
  lab.shear_rate = options_.rate;
  lab.shear_strain = options_.strain;
  lab.shear_max_speed = options_.max_speed;
  lab.shear_max_inertial = options_.max_inertial;
  // The lateral target: sigma3 drained; the total lateral stress at the start (contacts plus the
  // pore water at u0) for the cylinder method.
  lab.sigma3 = options_.drainage == Drainage::Drained ? options_.sigma3 : 0.0;
  if (options_.drainage == Drainage::Cylinder) {
    const PorePressure* water = sim.find_force<PorePressure>();
    if (!water) throw Error("a cylinder shear needs its pore network (prepare_shear)");
    lab.sigma3 = lateral_contact_stress + water->network().mean_pressure();
  }
  lab.height0 = sim.walls.height();
  lab.width0 = sim.walls.width();
  lab.area0 = sim.walls.area();
  lab.lateral_stress0 = lateral_contact_stress;
  lab.servo_integral = 0.0;
  lab.shear_end_height = lab.shear_end_width = 0.0;
  lab.axial_rate = capped_rate(sim);
  set_wall_velocities(sim);
}

void ShearStage::set_wall_velocities(Simulation& sim) {
  Walls& w = sim.walls;
  // Each of the top and bottom walls at half the axial rate in force times H0.
  const double axial_speed = 0.5 * sim.lab.axial_rate * sim.lab.height0;
  w.velocity[kBottom] = axial_speed;
  w.velocity[kTop] = -axial_speed;
  // Constant volume: the width of the next step follows from the next height, W' = A0 / H'.
  const double dt = servo_.dt;
  const double next_height =
      (w.position[kTop] + w.velocity[kTop] * dt) - (w.position[kBottom] + w.velocity[kBottom] * dt);
  const double keep_area = 0.5 * (w.area() / next_height - w.width()) / dt;
  switch (options_.drainage) {
    case Drainage::ConstantVolume: {
      const double next_width = sim.lab.area0 / next_height;
      set_pair_outward_speed(w, kPairX, 0.5 * (next_width - w.width()) / dt);
      return;
    }
    case Drainage::Cylinder: {
      // The total lateral stress: the contacts' stress on the walls plus the mean pore pressure,
      // held at its value at the start. The mean pressure (storage-weighted) follows the total
      // void at once, since the pipes only move water between pores, whereas the pressure in the
      // pores along a wall follows a wall's motion only after the pipes have spread it over the
      // sample (a few hundred steps): a servo on the wall's own water force oscillates with that
      // delay. The water's stiffness against the pair is then that of the sealed sample (both
      // walls move: twice a wall's), and the speed that keeps the current area is fed forward:
      // the water is nearly incompressible next to the skeleton, so the servo corrects only what
      // the skeleton and the water's own compressibility change. All of it is a function of the
      // current state (restarts continue bit-identically).
      // The network's reading at the positions of the contacts' (sim/pore_pressure.hpp).
      const PorePressure::ServoReading water = sim.find_force<PorePressure>()->servo_reading();
      servo_.water_stiffness[kPairX] =
          water.sealed_stiffness[kLeft] + water.sealed_stiffness[kRight];
      const double effective_target = sim.lab.sigma3 - water.mean_pressure;
      servo_pair(w, kPairX, effective_target, servo_, &sim.lab.servo_integral, keep_area);
      return;
    }
    case Drainage::Drained:
      break;
  }
  servo_pair(w, kPairX, sim.lab.sigma3, servo_, &sim.lab.servo_integral);
}

std::string prepare_shear(Simulation& sim, const ShearOptions& options) {
  // Before the run's first force evaluation, which reads the walls' velocities.
  if (options.resume_ended) sim.walls.velocity = sim.lab.shear_end_velocity;
  if (options.drainage != Drainage::Cylinder) {
    if (!options.resume) sim.remove_force(PorePressure::kKind);
    return "";
  }
  if (options.resume && sim.find_force<PorePressure>()) return "";
  if (options.resume)
    throw Error("shear resume: the restart file has no pore network for this cylinder shear");
  require_walls(sim, "shear");
  const CylinderSettings& c = sim.lab.cylinder;
  PoreNetworkSettings settings;
  settings.kw = c.kw;
  settings.viscosity = c.viscosity;
  settings.diameter = c.diameter;
  settings.u0 = c.u0;
  settings.thickness = sim.thickness;
  sim.update_outlines();
  auto made = std::make_unique<PorePressure>(settings, c.remesh_every);
  made->start(sim.particles, sim.shapes, sim.walls, sim.lab.drains);
  PorePressure& water = *made;
  sim.add_force(std::move(made));
  // The water's stiffness may need a shorter step than the contacts' (timestep auto only).
  const double contacts = sim.timestep();
  double bound_at_contacts = 0.0;  // the water's bound at the contacts' step, for the log
  const double limited = water_limited_timestep(sim, water, contacts, &bound_at_contacts);
  {
    std::ostringstream os;
    os << "pore network: " << water.network().pore_count() << " pores, Kw " << c.kw
       << " Pa; the water allows a step of " << bound_at_contacts
       << " s, the contacts' step is " << contacts << " s";
    sim.log().line(os.str());
  }
  std::ostringstream os;
  if (limited < contacts && !sim.timestep_is_auto()) {
    os << "the fixed time step " << contacts << " s is longer than the " << limited
       << " s the pore water's stiffness allows: the run may be unstable (timestep auto "
          "shortens it)";
  } else if (limited < contacts) {
    water.set_step_limit(limited);
    os << "the pore water's stiffness shortens the time step from " << contacts << " s to "
       << limited << " s";
  }
  if (c.kw > kRealWaterBulkModulus && sim.particles.size() < kFewGrainsForStiffWater) {
    if (os.tellp() > 0) os << "; and ";
    os << "with water stiffer than real water (Kw " << c.kw << " Pa) on " << sim.particles.size()
       << " grains the mean pore pressure moves with the time step (undrained manual): check u "
          "against a shorter fixed step";
  }
  return os.str();
}

void ShearStage::end_of_step(Simulation& sim) {
  if (options_.max_inertial > 0.0 && sim.step % kInertialCheckEvery == 0)
    sim.lab.axial_rate = capped_rate(sim);
  set_wall_velocities(sim);
  if (finished(sim)) {
    // The walls stop; where and how they would have gone on is kept for `shear resume strain`.
    Laboratory& lab = sim.lab;
    lab.shear_end_height = sim.walls.height();
    lab.shear_end_width = sim.walls.width();
    lab.shear_end_velocity = sim.walls.velocity;
    sim.walls.velocity.fill(0.0);
  }
}

bool ShearStage::finished(const Simulation& sim) const {
  return shear_axial_strain(sim) >= options_.strain;  // 0 before a shear, and strain > 0
}

double ShearStage::progress(const Simulation& sim) const {
  return std::clamp(shear_axial_strain(sim) / options_.strain, 0.0, 1.0);
}

}  // namespace polydem

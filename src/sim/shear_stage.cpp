// The axial shear (ShearStage, sim/laboratory.hpp): the faces normal to y move together at the
// axial rate, the lateral faces follow the drainage mode; and what `shear resume` continues.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "sim/laboratory.hpp"
#include "sim/pore_pressure.hpp"
#include "sim/simulation.hpp"
#include "sim/value_checks.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace polydem {

ShearStage::ShearStage(ShearOptions options, Measure mean_stress)
    : options_(options), mean_stress_(std::move(mean_stress)) {
  if (!(options_.rate > 0.0)) throw Error("rate must be positive");
  if (!(options_.strain > 0.0) || options_.strain >= 1.0) throw Error("strain must be in (0, 1)");
  if (options_.drainage == Drainage::Drained && options_.path != ShearPath::ConstantMean &&
      !(options_.sigma3 > 0.0))
    throw Error("sigma3 must be positive for a drained shear");
  if (options_.path == ShearPath::ConstantMean && options_.drainage != Drainage::Drained)
    throw Error(
        "path constant_p is a drained path (undrained, the volume, not the mean stress, is "
        "held): give `drained` first");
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
  if (!(allowed > floor)) {
    if (floor_checks_ == 0) warn_floor(sim, p);
    ++floor_checks_;
  }
  lowest_rate_ = std::min(lowest_rate_, rate);
  return rate;
}

// Said when it happens, not only at the end of the shear: a liquefying sample may sit at the
// floor for most of the run (manual/tutorial.md, Loose undrained samples, has the recipe).
void ShearStage::warn_floor(const Simulation& sim, double mean_stress) const {
  std::ostringstream os;
  os << "shear: the inertial cap " << options_.max_inertial << " holds the axial rate at its floor "
     << kInertialRateFloor * options_.rate << " /s (" << kInertialRateFloor
     << " of the rate) from step " << sim.step() << ", axial strain " << shear_axial_strain(sim)
     << ": the particles' mean stress " << (mean_stress > 0.0 ? mean_stress : 0.0)
     << " Pa is too low for the cap (a liquefying sample); the shear goes on at the floor, "
        "and the progress estimate follows (manual/tutorial.md, Loose undrained samples)";
  sim.log().warning(os.str());
}

double shear_axial_strain(const Simulation& sim) {
  const double h0 = sim.lab().height0;
  return h0 > 0.0 ? (h0 - sim.boundary().height()) / h0 : 0.0;
}

double shear_path_strain(const Simulation& sim) {
  const double ea = shear_axial_strain(sim);
  return sim.lab().shear_path == ShearPath::Extension ? -ea : ea;
}

ShearOptions resume_options(const Simulation& sim, double strain) {
  const Laboratory& lab = sim.lab();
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
  options.path = lab.shear_path;
  options.sigma3 = lab.sigma3;
  options.max_speed = lab.shear_max_speed;
  options.max_inertial = lab.shear_max_inertial;
  options.resume = true;
  options.resume_ended = ended;
  if (strain > 0.0) {
    if (!sim.boundary().present()) throw Error("shear resume: no walls");
    const double reached = shear_path_strain(sim);
    if (!(strain < 1.0))
      throw Error("shear resume: strain must be below 1 (got " + value_text(strain) + ")");
    if (!(strain > reached))
      throw Error("shear resume: the shear is already at axial strain " + value_text(reached) +
                  ", not below " + value_text(strain));
    if (ended && (sim.boundary().height() != lab.shear_end_height ||
                  sim.boundary().width() != lab.shear_end_width))
      throw Error(
          "shear resume: the walls have moved since the shear ended (consolidate moves "
          "them): start a new shear with `shear axial ...`");
    options.strain = strain;
  }
  return options;
}

void ShearStage::setup(Simulation& sim) {
  require_sample(sim, "shear");
  servo_ = make_servo(sim, options_.alpha, options_.max_speed);
  servo_.integral_steps = kShearServoIntegralSteps;
  // d and rho of the inertial number: the grains' size and density do not change in a shear.
  particle_size_ = mean_particle_size(sim);
  density_ = grain_density(sim);
  lowest_rate_ = options_.rate;
  cap_checks_ = capped_checks_ = floor_checks_ = 0;
  Laboratory& lab = sim.lab();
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
  const double lateral_contact_stress = pair_stress(sim.boundary(), kPairX, sim.thickness());
  if (options_.drainage == Drainage::Cylinder && !(lateral_contact_stress > 0.0)) {
    sim.remove_force(PorePressure::kKind);  // a refused shear leaves no pore network behind
    throw Error(
        "an undrained cylinder shear needs a sample that presses on its lateral walls "
        "(their contact stress is " +
        value_text(lateral_contact_stress == 0.0 ? 0.0 : lateral_contact_stress) +
        " Pa): consolidate it first (consolidate P), or read the restart of a "
        "consolidated sample");
  }
  if (options_.path == ShearPath::ConstantMean && !(lateral_contact_stress > 0.0))
    throw Error(
        "a constant_p shear needs a sample that presses on its walls (the lateral contact "
        "stress is " +
        value_text(lateral_contact_stress == 0.0 ? 0.0 : lateral_contact_stress) +
        " Pa): consolidate it first");
  lab.sheared = true;
  lab.shearing = true;
  lab.shear_drainage = options_.drainage;
  lab.shear_path = options_.path;
  // p0 of a constant_p shear: the walls' mean stress at the start.
  lab.mean_stress0 =
      options_.path == ShearPath::ConstantMean
          ? 0.5 * (lateral_contact_stress + pair_stress(sim.boundary(), kPairY, sim.thickness()))
          : 0.0;
  lab.shear_rate = options_.rate;
  lab.shear_strain = options_.strain;
  lab.shear_max_speed = options_.max_speed;
  lab.shear_max_inertial = options_.max_inertial;
  // The lateral target: sigma3 drained; the total lateral stress at the start (contacts plus the
  // pore water at u0) for the cylinder method.
  // (constant_p: the lateral stress of the start, where its target begins.)
  lab.sigma3 = options_.drainage == Drainage::Drained ? options_.sigma3 : 0.0;
  if (options_.path == ShearPath::ConstantMean) lab.sigma3 = lateral_contact_stress;
  if (options_.drainage == Drainage::Cylinder) {
    const PorePressure* water = sim.find_force<PorePressure>();
    if (!water) throw Error("a cylinder shear needs its pore network (prepare_shear)");
    lab.sigma3 = lateral_contact_stress + water->network().mean_pressure();
  }
  lab.height0 = sim.boundary().height();
  lab.width0 = sim.boundary().width();
  lab.area0 = sim.boundary().area();
  lab.lateral_stress0 = lateral_contact_stress;
  lab.servo_integral = 0.0;
  lab.shear_end_height = lab.shear_end_width = 0.0;
  lab.axial_rate = capped_rate(sim);
  set_wall_velocities(sim);
}

namespace {
// The lateral control of a drained shear: sigma3, or 2 p0 - s_axial on the constant_p path.
AxisControl drained_lateral(const Laboratory& lab) {
  if (lab.shear_path == ShearPath::ConstantMean)
    return AxisControl::coupled(Coupling::ConstantMean, lab.mean_stress0);
  return AxisControl::stress(lab.sigma3);
}
}  // namespace

void ShearStage::set_wall_velocities(Simulation& sim) {
  Boundary& w = sim.boundary();
  Laboratory& lab = sim.lab();
  // Each of the top and bottom walls at half the axial rate in force times H0, inwards (outwards
  // in extension).
  const double axial_rate =
      lab.shear_path == ShearPath::Extension ? -lab.axial_rate : lab.axial_rate;
  drive_axis(w, kPairY, AxisControl::strain_rate(axial_rate, lab.height0), servo_);
  drive_lateral(sim, options_.drainage, servo_);
}

void drive_lateral(Simulation& sim, Drainage drainage, ServoSettings& servo) {
  Boundary& w = sim.boundary();
  Laboratory& lab = sim.lab();
  // Constant volume: the width of the next step follows from the next height, W' = A0 / H'.
  const double dt = servo.dt;
  switch (drainage) {
    case Drainage::ConstantVolume: {
      const double keep_area = constant_area_speed(w, lab.area0, dt);
      const PoreNetworkSettings& water = lab.cylinder;
      if (!water.cavitates()) {
        set_pair_outward_speed(w, kPairX, keep_area);
        return;
      }
      // Cavitation: the water cannot pull below its vapour pressure PV, so the lateral walls'
      // effective stress cannot exceed s3'(start) + u0 - PV (u = s3'(start) - s3' stops at
      // PV - u0). Past it the sample dilates at that stress, the volume beyond A0 being vapour,
      // and it contracts back at that stress, until the vapour is gone and the area is A0 again.
      const double cap = lab.lateral_stress0 + water.u0 - water.vapour_pressure;
      const double outward =
          drive_axis(w, kPairX, AxisControl::stress(cap), servo, 0.0, &lab.servo_integral);
      if (outward <= keep_area) {
        set_pair_outward_speed(w, kPairX, keep_area);
        lab.servo_integral = 0.0;
      }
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
      const double keep_area = constant_area_speed(w, w.area(), dt);
      const PorePressure::ServoReading water = sim.find_force<PorePressure>()->servo_reading();
      servo.water_stiffness[kPairX] =
          water.sealed_stiffness[kLeft] + water.sealed_stiffness[kRight];
      const double effective_target = lab.sigma3 - water.mean_pressure;
      drive_axis(w, kPairX, AxisControl::stress(effective_target), servo, 0.0, &lab.servo_integral,
                 keep_area);
      return;
    }
    case Drainage::Drained:
      break;
  }
  drive_axis(w, kPairX, drained_lateral(lab), servo, pair_stress(w, kPairY, sim.thickness()),
             &lab.servo_integral);
}

void ShearStage::end_of_step(Simulation& sim) {
  if (options_.max_inertial > 0.0 && sim.step() % kInertialCheckEvery == 0)
    sim.lab().axial_rate = capped_rate(sim);
  set_wall_velocities(sim);
  if (finished(sim)) {
    // The shear has ended: the walls stop, and where and how they would have gone on is kept
    // for `shear resume strain`. The record is that of an ended shear from this step on, so a
    // checkpoint of this step is the state the run leaves, which read_restart accepts.
    Laboratory& lab = sim.lab();
    lab.shearing = false;
    lab.shear_end_height = sim.boundary().height();
    lab.shear_end_width = sim.boundary().width();
    lab.shear_end_velocity = sim.boundary().face_velocities();
    sim.boundary().stop();
  }
}

bool ShearStage::finished(const Simulation& sim) const {
  return shear_path_strain(sim) >= options_.strain;  // 0 before a shear, and strain > 0
}

double ShearStage::progress(const Simulation& sim) const {
  return std::clamp(shear_path_strain(sim) / options_.strain, 0.0, 1.0);
}

double ShearStage::steps_left(const Simulation& sim) const {
  const double rate = sim.lab().axial_rate;  // in force: R, or less under the inertial cap
  const double dt = sim.timestep();
  if (!(rate > 0.0) || !(dt > 0.0)) return -1.0;
  return std::max(0.0, options_.strain - shear_path_strain(sim)) / (rate * dt);
}

}  // namespace polydem

// Cyclic loading (CyclicStage, sim/laboratory.hpp): the axial faces driven by a deviator
// q(t) = q_mean + q_amp sin(2 pi t / T) through the servo, or by an axial strain
// ea(t) = A sin(2 pi t / T); the lateral faces by the drainage's rule (drive_lateral), until the
// cycles are done or a liquefaction criterion is reached.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "sim/laboratory.hpp"
#include "sim/pore_pressure.hpp"
#include "sim/simulation.hpp"
#include "sim/value_checks.hpp"
#include "util/constants.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace polydem {

namespace {

constexpr double kTwoPi = 2.0 * kPi;

// The excess pore pressure the criterion reads: constant volume s3'(start) - s3', the cylinder
// method the network's mean pressure over u0; 0 drained.
double cyclic_excess_pressure(const Simulation& sim) {
  const Laboratory& lab = sim.lab();
  if (lab.shear_drainage == Drainage::Cylinder) {
    // The network's reading of the step (its own state may be a step behind until a writer
    // completes it), as the lateral servo reads it.
    const PorePressure* water = sim.find_force<PorePressure>();
    return water ? water->servo_reading().mean_pressure - sim.lab().cylinder.u0 : 0.0;
  }
  if (lab.shear_drainage == Drainage::ConstantVolume)
    return lab.lateral_stress0 - pair_stress(sim.boundary(), kPairX, sim.thickness());
  return 0.0;
}

}  // namespace

std::string cyclic_options_problem(const CyclicOptions& o) {
  std::ostringstream os;
  if (!(o.period > 0.0) || !std::isfinite(o.period))
    os << "period T must be positive and finite (got " << value_text(o.period) << ")";
  else if (o.cycles < 1)
    os << "cycles N must be 1 or more (got " << o.cycles << ")";
  else if (o.strain_controlled && !(o.strain_amp > 0.0 && o.strain_amp < 0.5))
    os << "the axial strain amplitude must be in (0, 0.5) (got " << value_text(o.strain_amp) << ")";
  else if (!o.strain_controlled && !(o.csr > 0.0) && !(o.q_amp > 0.0 && std::isfinite(o.q_amp)))
    os << "the deviator amplitude must be positive and finite: give qamp Q or csr CSR";
  else if (!o.strain_controlled && !std::isfinite(o.q_mean))
    os << "qmean must be finite (got " << value_text(o.q_mean) << ")";
  else if (!(o.ru_limit >= 0.0 && std::isfinite(o.ru_limit)))
    os << "ru must be 0 (no criterion) or positive (got " << value_text(o.ru_limit) << ")";
  else if (!(o.da_limit >= 0.0 && o.da_limit < 1.0))
    os << "da must be 0 (no criterion) or in (0, 1) (got " << value_text(o.da_limit) << ")";
  else if (o.drainage == Drainage::Drained && !(o.sigma3 > 0.0))
    os << "a drained cyclic test needs sigma3: give 'sigma3 P' or consolidate first";
  return os.str();
}

double cycles_done(const Simulation& sim) {
  const CyclicRecord& c = sim.lab().cyclic;
  if (!(c.period > 0.0)) return 0.0;
  return std::max(0.0, (sim.time() - c.start_time) / c.period);
}

double cycle_phase(const Simulation& sim) {
  const double n = cycles_done(sim);
  return n - std::floor(n);
}

CyclicOptions cyclic_options_of(const CyclicRecord& c) {
  CyclicOptions o;
  o.strain_controlled = c.strain_controlled;
  o.q_mean = c.q_mean;
  o.q_amp = c.q_amp;
  o.strain_amp = c.strain_amp;
  o.period = c.period;
  o.cycles = c.cycles;
  o.ru_limit = c.ru_limit;
  o.da_limit = c.da_limit;
  o.max_speed = c.max_speed;
  o.max_inertial = c.max_inertial;
  return o;
}

CyclicOptions resume_cyclic_options(const Simulation& sim) {
  const Laboratory& lab = sim.lab();
  if (!lab.cyclic.running)
    throw Error(
        "no cyclic test to resume: the state was not saved during one (write it with "
        "`restart N FILE` while `cyclic` runs)");
  CyclicOptions o = cyclic_options_of(lab.cyclic);
  o.drainage = lab.shear_drainage;
  o.sigma3 = lab.sigma3;
  o.resume = true;
  return o;
}

CyclicStage::CyclicStage(CyclicOptions options, Measure mean_stress)
    : options_(options), mean_stress_(std::move(mean_stress)) {
  const std::string problem = cyclic_options_problem(options_);
  if (!problem.empty()) throw Error(problem);
  if (options_.max_inertial > 0.0 && !mean_stress_)
    throw Error("the inertial cap needs the particles' mean stress");
}

// The axial servo's cap under `inertial I`: the wall speed at which the axial strain rate is
// I sqrt(p' / rho) / d, each wall H0 / 2 of it, between 1/100 of the default cap and the cap.
void CyclicStage::update_speed_cap(Simulation& sim) {
  CyclicRecord& c = sim.lab().cyclic;
  if (!(c.max_inertial > 0.0)) return;
  const double p = mean_stress_(sim);
  const double d = mean_particle_size(sim);
  const double rho = grain_density(sim);
  const double rate = p > 0.0 && d > 0.0 ? c.max_inertial / (d * std::sqrt(rho / p)) : 0.0;
  c.speed_cap =
      std::clamp(0.5 * rate * sim.lab().height0, kInertialRateFloor * default_cap_, default_cap_);
}

void CyclicStage::setup(Simulation& sim) {
  require_sample(sim, "cyclic");
  servo_ = make_servo(sim, options_.alpha, options_.max_speed);
  servo_.integral_steps = kShearServoIntegralSteps;
  default_cap_ = servo_.max_speed;
  Laboratory& lab = sim.lab();
  if (options_.resume) {
    lab.cyclic.running = true;  // the cap in force, the integral and the extremes are saved
    return;
  }
  const double t = sim.thickness();
  const double lateral = pair_stress(sim.boundary(), kPairX, t);
  const double axial = pair_stress(sim.boundary(), kPairY, t);
  if (!(lateral > 0.0) || !(axial > 0.0))
    throw Error("a cyclic test needs a sample that presses on its walls (consolidate it first)");
  // The reference state of the strains and of u, as a shear records it (not a running shear:
  // `shear resume` has nothing to continue).
  lab.sheared = true;
  lab.shearing = false;
  lab.shear_drainage = options_.drainage;
  lab.shear_path = ShearPath::Compression;
  lab.height0 = sim.boundary().height();
  lab.width0 = sim.boundary().width();
  lab.area0 = sim.boundary().area();
  lab.lateral_stress0 = lateral;
  lab.sigma3 = options_.drainage == Drainage::Drained ? options_.sigma3 : 0.0;
  if (options_.drainage == Drainage::Cylinder) {
    const PorePressure* water = sim.find_force<PorePressure>();
    if (!water) throw Error("a cylinder cyclic test needs its pore network (prepare_shear)");
    lab.sigma3 = lateral + water->network().mean_pressure();
  }
  lab.servo_integral = 0.0;
  lab.shear_end_height = lab.shear_end_width = 0.0;
  lab.axial_rate = 0.0;
  CyclicRecord& c = lab.cyclic;
  c = CyclicRecord{};
  c.running = true;
  c.strain_controlled = options_.strain_controlled;
  c.mean_stress0 = 0.5 * (lateral + axial);
  c.q_mean = options_.q_mean;
  c.q_amp = options_.csr > 0.0 ? 2.0 * options_.csr * c.mean_stress0 : options_.q_amp;
  c.strain_amp = options_.strain_amp;
  c.period = options_.period;
  c.cycles = options_.cycles;
  c.ru_limit = options_.ru_limit;
  c.da_limit = options_.da_limit;
  c.start_time = sim.time();
  c.max_speed = options_.max_speed;
  c.max_inertial = options_.max_inertial;
  update_speed_cap(sim);
  set_wall_velocities(sim);
}

void CyclicStage::set_wall_velocities(Simulation& sim) {
  Boundary& w = sim.boundary();
  Laboratory& lab = sim.lab();
  const CyclicRecord& c = lab.cyclic;
  const double dt = servo_.dt;
  // The phase at the end of the next step: the walls move towards it.
  const double angle = kTwoPi * (sim.time() + dt - c.start_time) / c.period;
  if (c.strain_controlled) {
    // ea(t) = A sin(2 pi t / T): each face moves by half the height's change to the target.
    const double target_height = lab.height0 * (1.0 - c.strain_amp * std::sin(angle));
    set_pair_outward_speed(w, kPairY, 0.5 * (target_height - w.height()) / dt);
  } else {
    // The axial wall stress at the lateral one plus q(t), at most at the inertial cap's speed.
    const AxisControl axial =
        AxisControl::coupled(Coupling::Offset, c.q_mean + c.q_amp * std::sin(angle));
    ServoSettings capped = servo_;
    if (c.speed_cap > 0.0) capped.max_speed = c.speed_cap;
    drive_axis(w, kPairY, axial, capped, pair_stress(w, kPairX, sim.thickness()),
               &lab.cyclic.axial_integral);
  }
  drive_lateral(sim, lab.shear_drainage, servo_);
}

void CyclicStage::end_of_step(Simulation& sim) {
  CyclicRecord& c = sim.lab().cyclic;
  if (c.max_inertial > 0.0 && sim.step() % kInertialCheckEvery == 0) update_speed_cap(sim);
  // The double amplitude of the axial strain within the current cycle.
  const long cycle = static_cast<long>(std::floor(cycles_done(sim)));
  const double ea = shear_axial_strain(sim);
  if (cycle != c.extremes_cycle) {
    c.extremes_cycle = cycle;
    c.ea_min = c.ea_max = ea;
  }
  c.ea_min = std::min(c.ea_min, ea);
  c.ea_max = std::max(c.ea_max, ea);
  if (c.cycles_to_criterion <= 0.0) {
    const double s3 = sim.lab().lateral_stress0;
    const bool by_pressure = c.ru_limit > 0.0 && sim.lab().shear_drainage != Drainage::Drained &&
                             cyclic_excess_pressure(sim) >= c.ru_limit * s3;
    const bool by_strain = c.da_limit > 0.0 && c.ea_max - c.ea_min >= c.da_limit;
    if (by_pressure || by_strain) {
      c.cycles_to_criterion = cycles_done(sim);
      c.criterion = by_pressure ? 1 : 2;
    }
  }
  if (finished(sim)) {
    c.running = false;
    sim.boundary().stop();
    return;
  }
  set_wall_velocities(sim);
}

bool CyclicStage::finished(const Simulation& sim) const {
  const CyclicRecord& c = sim.lab().cyclic;
  return c.cycles_to_criterion > 0.0 || cycles_done(sim) >= static_cast<double>(c.cycles);
}

double CyclicStage::progress(const Simulation& sim) const {
  const CyclicRecord& c = sim.lab().cyclic;
  return std::clamp(cycles_done(sim) / static_cast<double>(c.cycles), 0.0, 1.0);
}

double CyclicStage::steps_left(const Simulation& sim) const {
  const CyclicRecord& c = sim.lab().cyclic;
  const double dt = sim.timestep();
  if (!(dt > 0.0)) return -1.0;
  return std::max(0.0, static_cast<double>(c.cycles) - cycles_done(sim)) * c.period / dt;
}

std::string CyclicStage::progress_note(const Simulation& sim) const {
  std::ostringstream os;
  os.precision(3);
  os << "cycle " << cycles_done(sim) << " of " << sim.lab().cyclic.cycles;
  return os.str();
}

std::string CyclicStage::report(const Simulation& sim) const {
  const CyclicRecord& c = sim.lab().cyclic;
  std::ostringstream os;
  os << drainage_name(sim.lab().shear_drainage) << ", ";
  if (c.strain_controlled)
    os << "axial strain amplitude " << c.strain_amp;
  else
    os << "q = " << c.q_mean << " + " << c.q_amp << " sin(2 pi t / " << c.period << ") Pa (CSR "
       << c.q_amp / (2.0 * c.mean_stress0) << ")";
  os << ": " << cycles_done(sim) << " cycles";
  if (c.criterion == 1)
    os << "; liquefied (u / s3'0 >= " << c.ru_limit << ") at cycle " << c.cycles_to_criterion;
  else if (c.criterion == 2)
    os << "; liquefied (double-amplitude axial strain >= " << c.da_limit << ") at cycle "
       << c.cycles_to_criterion;
  else
    os << "; no liquefaction criterion reached";
  return os.str();
}

}  // namespace polydem

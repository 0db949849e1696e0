// shear axial rate R strain S [path compression|extension|constant_p] [sigma3 P] [vmax V]
//   [inertial I] | shear resume [strain S]
#include <algorithm>
#include <cmath>
#include <sstream>

#include "analysis/soil.hpp"
#include "io/thermo_writer.hpp"
#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "sim/laboratory.hpp"
#include "sim/motion_guard.hpp"
#include "sim/pore_pressure.hpp"
#include "sim/simulation.hpp"
#include "sim/value_checks.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace polydem::script {

namespace {

constexpr const char* kUsage =
    "shear axial rate R strain S [path compression|extension|constant_p] [sigma3 P] [vmax V] "
    "[inertial I] | shear resume [strain S]";

// Stops the walls and ends the shear state when the run ends, also by an error.
struct ShearScope {
  Simulation& sim;
  ~ShearScope() {
    sim.boundary().stop();
    sim.lab().shearing = false;
  }
};

ShearOptions parse_shear(Context& ctx, const Args& args) {
  if (args[0] == "resume") {
    if (args.size() == 1) return resume_options(ctx.sim);
    const Keywords kw(args, 1, {{"strain", 1}});
    const double strain = kw.number("strain", 0.0);
    if (!(strain > 0.0))
      throw Error("shear resume strain S: S must be positive (got " + polydem::value_text(strain) +
                  ")");
    return resume_options(ctx.sim, strain);
  }
  if (args[0] != "axial") throw Error("expected 'axial' or 'resume', got '" + args[0] + "'");
  const Keywords kw(
      args, 1,
      {{"rate", 1}, {"strain", 1}, {"path", 1}, {"sigma3", 1}, {"vmax", 1}, {"inertial", 1}});
  if (!kw.has("rate")) throw Error("'rate' is required: " + std::string(kUsage));
  if (!kw.has("strain")) throw Error("'strain' is required: " + std::string(kUsage));
  Simulation& sim = ctx.sim;
  ShearOptions options;
  options.rate = kw.number("rate", 0.0);
  options.strain = kw.number("strain", 0.0);
  options.drainage = sim.lab().drainage;
  if (kw.has("path")) {
    const std::string path = kw.word("path", "");
    if (!shear_path_from_name(path, options.path))
      throw Error("unknown path '" + path + "': compression, extension or constant_p");
  }
  if (options.path == ShearPath::ConstantMean && options.drainage != Drainage::Drained)
    throw Error(std::string("path constant_p is a drained path (the shear would be ") +
                drainage_name(options.drainage) +
                ", which holds the volume, not the mean stress): give `drained` first");
  if (options.path == ShearPath::ConstantMean && kw.has("sigma3"))
    throw Error(
        "'sigma3' has no meaning on path constant_p (the lateral stress follows 2 p0 - s_axial "
        "from the mean stress p0 of the start): remove it");
  options.max_speed = kw.number("vmax", -1.0);
  if (kw.has("vmax") && !(options.max_speed > 0.0)) throw Error("vmax must be positive");
  options.max_inertial = kw.number("inertial", 0.0);
  if (kw.has("inertial") && !(options.max_inertial > 0.0 && std::isfinite(options.max_inertial)))
    throw Error("inertial I: the cap on the inertial number must be positive and finite (got " +
                polydem::value_text(options.max_inertial) + ")");
  if (options.path == ShearPath::ConstantMean) {
    // The lateral target follows the axial stress from the start's mean stress.
  } else if (options.drainage == Drainage::Drained) {
    // The consolidation's lateral stress: P, or K P after a k0 or ratio consolidation.
    options.sigma3 =
        kw.number("sigma3", sim.lab().consolidation_pressure * sim.lab().consolidation_ratio);
    if (kw.has("sigma3") && !(options.sigma3 > 0.0))
      throw Error("sigma3 must be positive (got " + polydem::value_text(options.sigma3) + ")");
    if (!(options.sigma3 > 0.0))
      throw Error("a drained shear needs sigma3: give 'sigma3 P' or consolidate first");
  } else if (options.drainage == Drainage::ConstantVolume) {
    // Constant volume moves the lateral walls to hold the area: no lateral stress target and
    // no lateral servo, so these words would be silently dropped.
    for (const char* unused : {"sigma3", "vmax"})
      if (kw.has(unused))
        throw Error(std::string("'") + unused +
                    "' has no meaning in an undrained constant_volume shear (the lateral walls "
                    "hold the area, not a stress): remove it, or give `drained` first");
  } else if (kw.has("sigma3")) {
    throw Error(
        "'sigma3' has no meaning in an undrained cylinder shear (the lateral walls hold the "
        "total stress of the start, the consolidation pressure plus u0): remove it, or give "
        "`drained` first");
  }
  return options;
}

// Each of the top and bottom walls moves at R H0 / 2; the lateral servo at most at vmax.
void check_shear_speeds(const Simulation& sim, const ShearOptions& options, double dt) {
  const double height0 = options.resume ? sim.lab().height0 : sim.boundary().height();
  std::ostringstream rate;
  rate << "the rate " << options.rate << " /s";
  check_wall_step(sim, 0.5 * options.rate * height0, dt, rate.str(), "the rate");
  if (options.max_speed > 0.0) {
    std::ostringstream vmax;
    vmax << "vmax " << options.max_speed << " m/s";
    check_wall_step(sim, options.max_speed, dt, vmax.str(), "vmax");
  }
}

void shear_command(Context& ctx, const Args& args) {
  require_args(args, 1, kUsage);
  Simulation& sim = ctx.sim;
  const ShearOptions options = parse_shear(ctx, args);
  if (!sim.boundary().present()) throw Error("no walls: give `walls box ...` first");
  if (sim.particles().empty()) throw Error("no particles to shear");

  ShearStage stage(options, particle_mean_stress);
  // The pore network of the cylinder method; the water may shorten the time step.
  const std::string water_warning = prepare_shear(sim, options);
  if (!water_warning.empty()) ctx.interpreter.warning(water_warning);
  // The number of steps the strain needs, plus margin; the stage stops at the strain.
  const double dt = sim.timestep();
  try {
    if (!(dt > 0.0)) throw Error("the time step is zero");
    check_shear_speeds(sim, options, dt);
  } catch (const Error&) {
    // A refused shear leaves no pore network of its own behind.
    if (!options.resume && options.drainage == Drainage::Cylinder)
      sim.remove_force(PorePressure::kKind);
    throw;
  }
  const double done = options.resume ? shear_path_strain(sim) : 0.0;
  // Under the inertial cap the rate may fall to its floor.
  const double slowest =
      options.max_inertial > 0.0 ? kInertialRateFloor * options.rate : options.rate;
  const double steps = std::max(0.0, options.strain - done) / (slowest * dt);
  if (steps > 1e12) throw Error("the shear would need more than 1e12 steps: raise the rate");
  const long max_steps = static_cast<long>(steps * 1.01) + 10;
  thermo_writer(sim);
  {
    ShearScope scope{sim};
    sim.run(max_steps, &stage);
  }
  std::ostringstream os;
  os << "sheared (" << drainage_name(options.drainage);
  if (options.path != ShearPath::Compression) os << ", " << shear_path_name(options.path);
  os << ") to axial strain " << shear_axial_strain(sim);
  ctx.log.line(os.str());
  if (stage.cap_checks() > 0) {
    std::ostringstream cap;
    cap << "inertial cap " << options.max_inertial << ": the axial rate was below " << options.rate
        << " /s at " << stage.capped_checks() << " of " << stage.cap_checks() << " checks, lowest "
        << stage.lowest_rate() << " /s";
    ctx.log.line(cap.str());
    if (stage.floor_checks() > 0) {
      std::ostringstream floor;
      floor << "inertial cap: at " << stage.floor_checks() << " of " << stage.cap_checks()
            << " checks the particles' mean stress was so low (or none) that the axial rate was "
               "held at its floor "
            << kInertialRateFloor * options.rate << " /s, and the inertial number was above "
            << options.max_inertial;
      ctx.interpreter.warning(floor.str());
    }
  }
  const PorePressure* water = sim.find_force<PorePressure>();
  if (water && water->steps() > 0) {
    const PorePressure& pores = *water;
    const double per_1000 = 1000.0 / static_cast<double>(pores.steps());
    std::ostringstream net;
    net << "pore network: " << pores.remeshes() << " remeshes in " << pores.steps()
        << " steps; per 1000 steps the pressure solve took " << pores.corrections() * per_1000
        << " corrections and " << pores.factorisations() * per_1000
        << " factorisations; the exact test for turned-over pores ran at "
        << pores.network().turnover_checks() << " steps";
    ctx.log.line(net.str());
  }
}

}  // namespace

void register_command_shear(Registry& registry) {
  registry.add({"shear", "biaxial shear at constant axial strain rate", shear_command});
}

}  // namespace polydem::script

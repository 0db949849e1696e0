// cyclic stress (qamp Q | csr CSR) period T [qmean QM] [cycles N] [ru R] [da D] [sigma3 P]
//   [vmax V] [inertial I] | cyclic strain A period T [cycles N] [ru R] [da D] [sigma3 P] |
//   cyclic resume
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
    "cyclic stress (qamp Q | csr CSR) period T [qmean QM] [cycles N] [ru R] [da D] [sigma3 P] "
    "[vmax V] [inertial I] | cyclic strain A period T [cycles N] [ru R] [da D] [sigma3 P] | "
    "cyclic resume";

struct CyclicScope {
  Simulation& sim;
  ~CyclicScope() {
    sim.boundary().stop();
    sim.lab().cyclic.running = false;
  }
};

CyclicOptions parse_cyclic(Context& ctx, const Args& args) {
  Simulation& sim = ctx.sim;
  if (args[0] == "resume") {
    require_at_most_args(args, 1, kUsage);
    return resume_cyclic_options(sim);
  }
  CyclicOptions o;
  std::size_t from = 1;
  if (args[0] == "strain") {
    require_args(args, 2, kUsage);
    o.strain_controlled = true;
    o.strain_amp = parse_number(args[1], "A");
    from = 2;
  } else if (args[0] != "stress") {
    throw Error("expected 'stress', 'strain' or 'resume', got '" + args[0] + "'");
  }
  const Keywords kw(args, from,
                    {{"qamp", 1},
                     {"csr", 1},
                     {"qmean", 1},
                     {"period", 1},
                     {"cycles", 1},
                     {"ru", 1},
                     {"da", 1},
                     {"sigma3", 1},
                     {"vmax", 1},
                     {"inertial", 1}});
  if (!kw.has("period")) throw Error("'period' is required: " + std::string(kUsage));
  o.period = kw.number("period", 0.0);
  o.cycles = kw.integer("cycles", o.cycles);
  o.ru_limit = kw.number("ru", o.ru_limit);
  o.da_limit = kw.number("da", o.da_limit);
  o.drainage = sim.lab().drainage;
  if (o.strain_controlled) {
    for (const char* word : {"qamp", "csr", "qmean", "vmax", "inertial"})
      if (kw.has(word))
        throw Error(std::string("'") + word +
                    "' has no meaning in a strain-controlled cyclic test (the axial walls follow "
                    "A sin(2 pi t / T)): remove it");
  } else {
    if (kw.has("qamp") == kw.has("csr"))
      throw Error("give one of qamp Q and csr CSR: " + std::string(kUsage));
    o.q_amp = kw.number("qamp", 0.0);
    o.csr = kw.number("csr", 0.0);
    if (kw.has("csr") && !(o.csr > 0.0 && o.csr < 10.0))
      throw Error("csr must be in (0, 10) (got " + polydem::value_text(o.csr) + ")");
    if (kw.has("qamp") && !(o.q_amp > 0.0))
      throw Error("qamp must be positive (got " + polydem::value_text(o.q_amp) + ")");
    o.q_mean = kw.number("qmean", 0.0);
    o.max_speed = kw.number("vmax", -1.0);
    if (kw.has("vmax") && !(o.max_speed > 0.0)) throw Error("vmax must be positive");
    o.max_inertial = kw.number("inertial", 0.0);
    if (kw.has("inertial") && !(o.max_inertial > 0.0 && std::isfinite(o.max_inertial)))
      throw Error("inertial I must be positive and finite (got " +
                  polydem::value_text(o.max_inertial) + ")");
  }
  if (o.drainage == Drainage::Drained)
    o.sigma3 =
        kw.number("sigma3", sim.lab().consolidation_pressure * sim.lab().consolidation_ratio);
  else if (kw.has("sigma3"))
    throw Error(
        "'sigma3' has no meaning in an undrained cyclic test: remove it, or give `drained`");
  if (kw.has("sigma3") && !(o.sigma3 > 0.0))
    throw Error("sigma3 must be positive (got " + polydem::value_text(o.sigma3) + ")");
  const std::string problem = cyclic_options_problem(o);
  if (!problem.empty()) throw Error(problem);
  return o;
}

void cyclic_command(Context& ctx, const Args& args) {
  require_args(args, 1, kUsage);
  Simulation& sim = ctx.sim;
  const CyclicOptions options = parse_cyclic(ctx, args);
  if (!sim.boundary().present()) throw Error("no walls: give `walls box ...` first");
  if (sim.particles().empty()) throw Error("no particles to load");
  CyclicStage stage(options, particle_mean_stress);
  // The pore network of the cylinder method, as a shear's (sim/cylinder_shear.cpp).
  ShearOptions water;
  water.drainage = options.drainage;
  water.resume = options.resume;
  water.rate = 2.0 * 3.14159265358979 * (options.strain_controlled ? options.strain_amp : 0.01) /
               options.period;
  const std::string water_warning = prepare_shear(sim, water);
  if (!water_warning.empty()) ctx.interpreter.warning(water_warning);
  const double dt = sim.timestep();
  if (!(dt > 0.0)) throw Error("the time step is zero");
  if (options.max_speed > 0.0) {
    std::ostringstream vmax;
    vmax << "vmax " << options.max_speed << " m/s";
    check_wall_step(sim, options.max_speed, dt, vmax.str(), "vmax");
  }
  const double left =
      static_cast<double>(options.cycles) - (options.resume ? cycles_done(sim) : 0.0);
  const double steps = left * options.period / dt;
  if (steps > 1e12) throw Error("the cyclic test would need more than 1e12 steps");
  const long max_steps = static_cast<long>(steps * 1.001) + 10;
  thermo_writer(sim);
  {
    CyclicScope scope{sim};
    sim.run(max_steps, &stage);
  }
  ctx.log.line("cyclic: " + stage.report(sim));
}

}  // namespace

void register_command_cyclic(Registry& registry) {
  registry.add({"cyclic",
                "cyclic loading (stress or strain controlled) to a liquefaction criterion",
                cyclic_command});
}

}  // namespace polydem::script

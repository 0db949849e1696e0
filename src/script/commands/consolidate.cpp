// consolidate P [k0 | ratio K] [tol T] [friction MU] [max_steps N] [ufr U] [vmax V] [hold N]
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "analysis/measure.hpp"
#include "io/thermo_writer.hpp"
#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "sim/laboratory.hpp"
#include "sim/motion_guard.hpp"
#include "sim/simulation.hpp"
#include "sim/value_checks.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace polydem::script {

namespace {

constexpr const char* kUsage =
    "consolidate P [k0 | ratio K] [tol T] [friction MU] [max_steps N] [ufr U] [vmax V] "
    "[hold N]";

// Restores the interparticle friction when consolidation ends, also by an error.
struct FrictionOverride {
  Simulation& sim;
  double saved;
  FrictionOverride(Simulation& s, double mu) : sim(s), saved(s.contact().friction_override) {
    if (mu >= 0.0) sim.modify_contact([mu](ContactSettings& c) { c.friction_override = mu; });
  }
  ~FrictionOverride() {
    sim.modify_contact([this](ContactSettings& c) { c.friction_override = saved; });
    sim.boundary().stop();
  }
};

// The stiffness number kappa = kn / (P t) (depth law; kn d / (P t) for the area law, d the mean
// grain size) is about the grain size over the overlap depth at P. Below 100 the overlaps are
// more than about 1% of the grains: the packing's void ratio, strength and dilatancy then depend
// on the contact stiffness, and at kappa near 10 the void ratio can even come out negative.
constexpr double kLowStiffnessNumber = 100.0;

void warn_of_soft_contacts(Context& ctx, double pressure) {
  const Simulation& sim = ctx.sim;
  double kn = INFINITY;  // the softest material of the grains
  for (const int m : sim.particles().material)
    kn = std::min(kn, sim.materials()[static_cast<std::size_t>(m)].kn);
  if (!(pressure > 0.0) || !std::isfinite(kn)) return;
  // kn as a force per overlap depth (the area law's kn times the grain size, as the contact law
  // takes it for the time step).
  const double stiffness = effective_normal_stiffness(sim.contact(), kn, mean_particle_size(sim));
  const double kappa = stiffness / (pressure * sim.thickness());
  if (kappa >= kLowStiffnessNumber) return;
  std::ostringstream text;
  text << "the stiffness number "
       << (sim.contact().normal == NormalLaw::Area ? "kn d / (P t)" : "kn / (P t)") << " = "
       << kappa << " at P = " << pressure << " Pa is below " << kLowStiffnessNumber
       << ": the grains will overlap by more than about 1/" << kappa
       << " of their size, and the void ratio, strength and dilatancy depend on the contact "
          "stiffness (raise kn or lower P)";
  ctx.interpreter.warning(text.str());
}

void consolidate_command(Context& ctx, const Args& args) {
  require_args(args, 1, kUsage);
  ConsolidationOptions options;
  options.pressure = parse_number(args[0], "P");
  const Keywords kw(args, 1,
                    {{"k0", 0},
                     {"ratio", 1},
                     {"tol", 1},
                     {"friction", 1},
                     {"max_steps", 1},
                     {"ufr", 1},
                     {"vmax", 1},
                     {"hold", 1}});
  if (kw.has("k0") && kw.has("ratio"))
    throw Error(
        "k0 and ratio exclude each other: k0 holds the lateral walls still, ratio K "
        "holds s3/s1 at K");
  if (kw.has("k0")) options.path = ConsolidationPath::K0;
  if (kw.has("ratio")) {
    options.path = ConsolidationPath::Ratio;
    options.ratio = kw.number("ratio", 1.0);
    const std::string problem = stress_ratio_problem(options.ratio);
    if (!problem.empty()) throw Error("ratio K: " + problem);
  }
  options.tolerance = kw.number("tol", 0.01);
  options.ufr_limit = kw.number("ufr", 0.01);
  options.max_speed = kw.number("vmax", -1.0);
  const double friction = kw.number("friction", -1.0);
  const long max_steps = kw.integer("max_steps", 2000000);
  options.hold_steps = kw.integer("hold", kDefaultConsolidationHold);
  if (options.hold_steps < 0) throw Error("hold must be zero or positive");
  if (kw.has("vmax") && !(options.max_speed > 0.0)) throw Error("vmax must be positive");
  if (!(options.tolerance > 0.0 && options.tolerance < 1.0))
    throw Error("tol must be in (0, 1) (got " + polydem::value_text(options.tolerance) + ")");
  if (!(options.ufr_limit > 0.0))
    throw Error("ufr must be positive (got " + polydem::value_text(options.ufr_limit) + ")");
  if (kw.has("friction") && friction < 0.0) throw Error("friction must be non-negative");
  if (max_steps < 1) throw Error("max_steps must be positive");
  if (kw.has("hold") && options.hold_steps >= max_steps)
    throw Error("hold " + std::to_string(options.hold_steps) + " cannot end within max_steps " +
                std::to_string(max_steps) +
                ": the walls are held still for the hold after the stress is reached; give "
                "max_steps above hold");
  Simulation& sim = ctx.sim;
  if (!sim.boundary().present()) throw Error("no walls: give `walls box ...` first");
  if (sim.particles().empty()) throw Error("no particles to consolidate");
  if (options.max_speed > 0.0) {
    std::ostringstream vmax;
    vmax << "vmax " << options.max_speed << " m/s";
    check_wall_step(sim, options.max_speed, sim.timestep(), vmax.str(), "vmax");
  }

  warn_of_soft_contacts(ctx, options.pressure);

  ConsolidationStage stage(options, unbalanced_force_ratio);
  thermo_writer(sim);
  {
    FrictionOverride scope(sim, friction);
    sim.run(max_steps, &stage);
  }
  if (!stage.converged()) {
    std::ostringstream os;
    os << "not converged in " << max_steps << " steps: " << stage.report(sim);
    if (options.hold_steps >= max_steps)
      os << "; max_steps is not longer than the hold (" << options.hold_steps << " steps)";
    os << "; raise max_steps, loosen tol or ufr, or check the stiffness";
    throw Error(os.str());
  }
  sim.lab().consolidation_pressure = options.pressure;
  // s3/s1 at the end: what a drained shear's default lateral stress follows.
  switch (options.path) {
    case ConsolidationPath::Isotropic:
      sim.lab().consolidation_ratio = 1.0;
      break;
    case ConsolidationPath::K0:
      sim.lab().consolidation_ratio = ConsolidationStage::stress_ratio(sim);
      break;
    case ConsolidationPath::Ratio:
      sim.lab().consolidation_ratio = options.ratio;
      break;
  }
  ctx.log.line("consolidated: " + stage.report(sim));
}

}  // namespace

void register_command_consolidate(Registry& registry) {
  registry.add({"consolidate", "isotropic, K0 or anisotropic consolidation by servo walls",
                consolidate_command});
}

}  // namespace polydem::script

// timestep DT | timestep auto SAFETY
#include <sstream>

#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace polydem::script {

namespace {
// The largest SAFETY a deck may set (manual/commands/timestep.md): the measured limit of dense
// sheared samples, 0.33 +- 0.01, rounded down.
constexpr double kMaxAutoSafety = 0.3;

void timestep_command(Context& ctx, const Args& args) {
  require_args(args, 1, "timestep DT | timestep auto SAFETY");
  if (args[0] == "auto") {
    require_args(args, 2, "timestep auto SAFETY");
    if (args.size() > 2) throw Error("timestep auto takes one value");
    const double safety = parse_number(args[1], "safety");
    if (safety > kMaxAutoSafety && safety <= 1.0) {  // above 1: the simulation's own range
      std::ostringstream os;
      os << "timestep auto " << args[1] << ": SAFETY above " << kMaxAutoSafety
         << " is beyond the stability limit of dense samples: drained shears of two 300-grain "
            "dense samples went unstable at 0.34 of the single-contact estimate (the contacts "
            "together vibrate about three times faster than one; thermo dtmulti estimates "
            "their limit)";
      throw Error(os.str());
    }
    ctx.sim.set_timestep_auto(safety);
  } else {
    if (args.size() > 1) throw Error("timestep takes one value");
    const std::string warning = ctx.sim.set_timestep(parse_number(args[0], "time step"));
    if (!warning.empty()) ctx.interpreter.warning(warning);
  }
  std::ostringstream os;
  os << "time step " << ctx.sim.timestep() << " s (critical estimate "
     << ctx.sim.critical_timestep() << " s)";
  ctx.log.line(os.str());
}
}  // namespace

void register_command_timestep(Registry& registry) {
  registry.add({"timestep", "set the time step, fixed or a fraction of the critical step",
                timestep_command});
}

}  // namespace polydem::script

// thermo N | thermo strain DE: a thermo row every N steps, or every DE of axial strain.
#include "io/thermo_writer.hpp"
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

constexpr const char* kUsage = "thermo N | thermo strain DE";

void thermo_command(Context& ctx, const Args& args) {
  require_args(args, 1, kUsage);
  if (args[0] == "strain") {
    require_args(args, 2, kUsage);
    require_at_most_args(args, 2, kUsage);
    thermo_writer(ctx.sim).set_interval(OutputInterval::axial_strain(parse_number(args[1], "DE")));
    return;
  }
  require_at_most_args(args, 1, kUsage);
  const long n = parse_integer(args[0], "N");
  if (n < 0) throw Error("thermo interval must be non-negative");
  thermo_writer(ctx.sim).set_interval(OutputInterval::steps(n));
}

}  // namespace

void register_command_thermo(Registry& registry) {
  registry.add(
      {"thermo", "print thermo output every N steps or every DE of axial strain", thermo_command});
}

}  // namespace polydem::script

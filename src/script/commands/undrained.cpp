// undrained constant_volume | undrained cylinder ...
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

constexpr const char* kUsage = "undrained constant_volume";

void undrained_command(Context& ctx, const Args& args) {
  require_args(args, 1, kUsage);
  if (args[0] == "constant_volume") {
    require_at_most_args(args, 1, kUsage);
    ctx.sim.lab.drainage = Drainage::ConstantVolume;
  } else if (args[0] == "cylinder") {
    throw Error(
        "the cylinder (pore network) method is not available yet: use "
        "'undrained constant_volume'");
  } else {
    throw Error("expected 'constant_volume' or 'cylinder', got '" + args[0] + "'");
  }
}

}  // namespace

void register_command_undrained(Registry& registry) {
  registry.add({"undrained", "the next shear is undrained", undrained_command});
}

}  // namespace polydem::script

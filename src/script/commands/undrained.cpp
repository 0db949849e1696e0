// undrained constant_volume | undrained cylinder kw KW viscosity MU diameter D u0 U0 [remesh N]
#include <cmath>
#include <sstream>

#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

constexpr const char* kUsage =
    "undrained constant_volume | undrained cylinder kw KW viscosity MU diameter D u0 U0 "
    "[remesh N]";

CylinderSettings parse_cylinder(const Args& args) {
  const Keywords kw(args, 1,
                    {{"kw", 1}, {"viscosity", 1}, {"diameter", 1}, {"u0", 1}, {"remesh", 1}});
  for (const char* required : {"kw", "viscosity", "diameter", "u0"})
    if (!kw.has(required)) throw Error(std::string("'") + required + "' is required: " + kUsage);
  CylinderSettings c;
  c.kw = kw.number("kw", 0.0);
  c.viscosity = kw.number("viscosity", 0.0);
  c.diameter = kw.number("diameter", 0.0);
  c.u0 = kw.number("u0", 0.0);
  c.remesh_every = kw.integer("remesh", c.remesh_every);
  // Ranges wide enough for any water, air-water mixture or pipe a study would use, narrow
  // enough that W = V (1 + u/Kw) and C = pi d^4 / (128 mu L) stay far from overflow; Kw up to
  // 100 times real water's (kMaxWaterBulkModulus says why; constant_volume is the stiff limit).
  auto in_range = [&](const char* name, double value, double lo, double hi, const char* what) {
    if (!(value >= lo && value <= hi)) {
      std::ostringstream os;
      os << name << " (" << what << ") must be in [" << lo << ", " << hi << "], got "
         << kw.word(name, "");
      throw Error(os.str());
    }
  };
  in_range("kw", c.kw, 1e3, kMaxWaterBulkModulus, "the bulk modulus of the water, Pa");
  in_range("viscosity", c.viscosity, 1e-7, 1e6, "Pa s");
  in_range("diameter", c.diameter, 1e-9, 1.0, "of the pipes, m");
  in_range("u0", c.u0, -kMaxPorePressure, kMaxPorePressure, "Pa");
  if (c.remesh_every < 1) throw Error("remesh must be at least 1 step");
  return c;
}

void undrained_command(Context& ctx, const Args& args) {
  require_args(args, 1, kUsage);
  if (args[0] == "constant_volume") {
    require_at_most_args(args, 1, kUsage);
    ctx.sim.lab().drainage = Drainage::ConstantVolume;
  } else if (args[0] == "cylinder") {
    ctx.sim.lab().cylinder = parse_cylinder(args);
    ctx.sim.lab().drainage = Drainage::Cylinder;
  } else {
    throw Error("expected 'constant_volume' or 'cylinder', got '" + args[0] + "'");
  }
}

}  // namespace

void register_command_undrained(Registry& registry) {
  registry.add({"undrained", "the next shear is undrained", undrained_command});
}

}  // namespace polydem::script

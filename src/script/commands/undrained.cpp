// undrained constant_volume | undrained cylinder kw KW viscosity MU diameter D u0 U0 [remesh N]
#include <cmath>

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
    if (!kw.has(required))
      throw Error(std::string("'") + required + "' is required: " + kUsage);
  CylinderSettings c;
  c.kw = kw.number("kw", 0.0);
  c.viscosity = kw.number("viscosity", 0.0);
  c.diameter = kw.number("diameter", 0.0);
  c.u0 = kw.number("u0", 0.0);
  c.remesh_every = kw.integer("remesh", c.remesh_every);
  if (!(c.kw > 0.0) || !std::isfinite(c.kw))
    throw Error("kw (the bulk modulus of the water) must be positive, got " + kw.word("kw", ""));
  if (!(c.viscosity > 0.0) || !std::isfinite(c.viscosity))
    throw Error("viscosity must be positive, got " + kw.word("viscosity", ""));
  if (!(c.diameter > 0.0) || !std::isfinite(c.diameter))
    throw Error("diameter (of the pipes) must be positive, got " + kw.word("diameter", ""));
  if (!std::isfinite(c.u0)) throw Error("u0 must be a finite pressure");
  if (c.remesh_every < 1) throw Error("remesh must be at least 1 step");
  return c;
}

void undrained_command(Context& ctx, const Args& args) {
  require_args(args, 1, kUsage);
  if (args[0] == "constant_volume") {
    require_at_most_args(args, 1, kUsage);
    ctx.sim.lab.drainage = Drainage::ConstantVolume;
  } else if (args[0] == "cylinder") {
    ctx.sim.lab.cylinder = parse_cylinder(args);
    ctx.sim.lab.drainage = Drainage::Cylinder;
  } else {
    throw Error("expected 'constant_volume' or 'cylinder', got '" + args[0] + "'");
  }
}

}  // namespace

void register_command_undrained(Registry& registry) {
  registry.add({"undrained", "the next shear is undrained", undrained_command});
}

}  // namespace polydem::script

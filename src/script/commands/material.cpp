// material NAME density RHO kn KN ks KS friction MU
#include "physics/material.hpp"

#include <cmath>

#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {
void material_command(Context& ctx, const Args& args) {
  require_args(args, 1, "material NAME density RHO kn KN ks KS friction MU");
  const Keywords kw(args, 1, {{"density", 1}, {"kn", 1}, {"ks", 1}, {"friction", 1}});
  for (const char* key : {"density", "kn", "ks", "friction"})
    if (!kw.has(key))
      throw Error(std::string("material ") + args[0] + ": '" + key + "' is required");
  Material m;
  m.name = args[0];
  m.density = kw.number("density", 0.0);
  m.kn = kw.number("kn", 0.0);
  m.ks = kw.number("ks", 0.0);
  m.friction = kw.number("friction", 0.0);
  if (!(m.density > 0.0)) throw Error("density must be positive");
  if (!(m.kn > 0.0)) throw Error("kn must be positive");
  if (!(m.ks >= 0.0)) throw Error("ks must be non-negative");
  if (!(m.friction >= 0.0)) throw Error("friction must be non-negative");
  if (ctx.sim.find_material(m.name) >= 0 && !ctx.sim.particles().empty())
    throw Error("material '" + m.name + "' cannot be redefined once particles exist");
  ctx.sim.add_material(m);
}
}  // namespace

void register_command_material(Registry& registry) {
  registry.add(
      {"material", "define a material: density, contact stiffnesses, friction", material_command});
}

}  // namespace polydem::script

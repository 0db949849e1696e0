// walls box X0 X1 Y0 Y1 [kn K] [ks K] [friction MU]
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "sim/value_checks.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

constexpr const char* kUsage = "walls box X0 X1 Y0 Y1 [kn K] [ks K] [friction MU]";

void walls_command(Context& ctx, const Args& args) {
  require_args(args, 5, kUsage);
  if (args[0] != "box") throw Error("expected 'box', got '" + args[0] + "'");
  const double x0 = parse_number(args[1], "X0");
  const double x1 = parse_number(args[2], "X1");
  const double y0 = parse_number(args[3], "Y0");
  const double y1 = parse_number(args[4], "Y1");
  const Keywords kw(args, 5, {{"kn", 1}, {"ks", 1}, {"friction", 1}});
  Walls walls;
  walls.active = true;
  walls.position = {x0, x1, y0, y1};
  throw_if(check_wall_box(walls.position));
  // Not given: the particle material's value (stored as -1).
  walls.kn = kw.number("kn", -1.0);
  walls.ks = kw.number("ks", -1.0);
  walls.friction = kw.number("friction", -1.0);
  if (kw.has("kn") && !(walls.kn > 0.0))
    throw Error("kn must be positive (got " + kw.word("kn", "") + ")");
  if (kw.has("ks") && !(walls.ks >= 0.0))
    throw Error("ks must be non-negative (got " + kw.word("ks", "") + ")");
  if (kw.has("friction") && !(walls.friction >= 0.0))
    throw Error("friction must be non-negative (got " + kw.word("friction", "") + ")");
  throw_if(check_wall_properties(walls));
  Simulation& sim = ctx.sim;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    if (check_particle_placement(walls, sim.particles().position[i], 0.0, sim.particles().id[i]))
      throw Error("particle " + std::to_string(sim.particles().id[i]) +
                  " lies outside the box: give `walls` before creating particles");
  sim.set_walls(walls);
  sim.lab() = Laboratory{};  // a new box: no consolidation, no shear yet
}

}  // namespace

void register_command_walls(Registry& registry) {
  registry.add({"walls", "define the four walls of the biaxial box", walls_command});
}

}  // namespace polydem::script

// walls box X0 X1 Y0 Y1 [kn K] [ks K] [friction MU]
#include "script/args.hpp"
#include "sim/simulation.hpp"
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
  if (!(x1 > x0) || !(y1 > y0)) throw Error("the box needs X0 < X1 and Y0 < Y1");
  const Keywords kw(args, 5, {{"kn", 1}, {"ks", 1}, {"friction", 1}});
  Simulation& sim = ctx.sim;
  for (std::size_t i = 0; i < sim.particles.size(); ++i) {
    const Vec2 x = sim.particles.position[i];
    if (x.x < x0 || x.x > x1 || x.y < y0 || x.y > y1)
      throw Error("particle " + std::to_string(sim.particles.id[i]) +
                  " lies outside the box: give `walls` before creating particles");
  }
  Walls walls;
  walls.active = true;
  walls.position = {x0, x1, y0, y1};
  walls.kn = kw.number("kn", -1.0);
  walls.ks = kw.number("ks", -1.0);
  walls.friction = kw.number("friction", -1.0);
  sim.walls = walls;
  sim.lab = Laboratory{};  // a new box: no consolidation, no shear yet
}

}  // namespace

void register_command_walls(Registry& registry) {
  registry.add({"walls", "define the four walls of the biaxial box", walls_command});
}

}  // namespace polydem::script

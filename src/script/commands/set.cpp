// set particle ID|all [vx V] [vy V] [omega W] [x X] [y Y] [angle DEG]
#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "sim/value_checks.hpp"
#include "util/constants.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

void set_command(Context& ctx, const Args& args) {
  require_args(args, 3, "set particle ID|all KEYWORD VALUE ...");
  if (args[0] != "particle") throw Error("expected 'particle', got '" + args[0] + "'");
  const Particles& p = ctx.sim.particles();
  std::size_t first = 0;
  std::size_t last = p.size();
  if (args[1] != "all") {
    const long id = parse_integer(args[1], "particle id");
    if (id < 1 || id > static_cast<long>(p.size()))
      throw Error("no particle with id " + args[1] + " (ids are 1 to " + std::to_string(p.size()) +
                  ")");
    first = static_cast<std::size_t>(p.index_of_id()[static_cast<std::size_t>(id - 1)]);
    last = first + 1;
  }
  const Keywords kw(args, 2,
                    {{"vx", 1}, {"vy", 1}, {"omega", 1}, {"x", 1}, {"y", 1}, {"angle", 1}});
  // Every particle is checked before any is changed, as a new particle would be (finite, inside
  // the walls): the command does all or nothing.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = first; i < last; ++i) {
      const Vec2 velocity{kw.number("vx", p.velocity[i].x), kw.number("vy", p.velocity[i].y)};
      const double omega = kw.number("omega", p.omega[i]);
      const Vec2 position{kw.number("x", p.position[i].x), kw.number("y", p.position[i].y)};
      const double angle = kw.has("angle") ? kw.number("angle", 0.0) * kDegree : p.angle[i];
      if (pass == 0) {
        throw_if(check_particle_placement(ctx.sim.boundary(), position, angle, p.id[i]));
        throw_if(check_particle_motion(velocity, omega, p.id[i]));
        continue;
      }
      ctx.sim.set_particle_motion(i, velocity, omega);
      ctx.sim.place_particle(i, position, angle);
    }
  }
}

}  // namespace

void register_command_set(Registry& registry) {
  registry.add({"set", "set velocities, spin or position of particles", set_command});
}

}  // namespace polydem::script

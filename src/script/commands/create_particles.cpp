// create_particles random N shapes S1 S2 ... [fractions f1 f2 ...] material M seed SEED
//                  [region X0 X1 Y0 Y1]
// create_particles single SHAPE X Y [angle DEG] [material M]
#include <sstream>

#include "script/args.hpp"
#include "sim/sample.hpp"
#include "sim/simulation.hpp"
#include "util/constants.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace polydem::script {

namespace {

int shape_index(const Simulation& sim, const std::string& name) {
  const int k = sim.find_shape(name);
  if (k < 0) throw Error("unknown shape '" + name + "'");
  return k;
}

int material_index(const Simulation& sim, const Keywords& kw) {
  if (!kw.has("material")) {
    if (sim.materials().empty()) throw Error("no material defined");
    return 0;
  }
  const std::string name = kw.word("material", "");
  const int k = sim.find_material(name);
  if (k < 0) throw Error("unknown material '" + name + "'");
  return k;
}

void create_single(Context& ctx, const Args& args) {
  require_args(args, 4, "create_particles single SHAPE X Y [angle DEG] [material M]");
  Simulation& sim = ctx.sim;
  const int shape = shape_index(sim, args[1]);
  const Vec2 x{parse_number(args[2], "x"), parse_number(args[3], "y")};
  const Keywords kw(args, 4, {{"angle", 1}, {"material", 1}});
  const int material = material_index(sim, kw);
  sim.add_particle(shape, material, x, kw.number("angle", 0.0) * kDegree);
}

void create_random(Context& ctx, const Args& args) {
  require_args(args, 2, "create_particles random N shapes S1 ... material M seed SEED");
  Simulation& sim = ctx.sim;
  RandomSampleSpec spec;
  spec.count = parse_integer(args[1], "N");
  const Keywords kw(args, 2,
                    {{"shapes", kVariadic},
                     {"fractions", kVariadic},
                     {"material", 1},
                     {"seed", 1},
                     {"region", 4}});
  if (!kw.has("shapes")) throw Error("'shapes' is required");
  if (!kw.has("seed")) throw Error("'seed' is required");
  for (const auto& name : kw.values("shapes")) spec.shapes.push_back(shape_index(sim, name));
  if (kw.has("fractions")) {
    for (const auto& f : kw.values("fractions"))
      spec.fractions.push_back(parse_number(f, "fraction"));
    if (spec.fractions.size() != spec.shapes.size()) throw Error("give one fraction per shape");
  } else {
    spec.fractions.assign(spec.shapes.size(), 1.0);
  }
  spec.material = material_index(sim, kw);
  const long seed = kw.integer("seed", 0);
  if (seed <= 0) throw Error("seed must be a positive integer");
  spec.seed = static_cast<unsigned long long>(seed);
  if (kw.has("region")) {
    const auto& r = kw.values("region");
    spec.x0 = parse_number(r[0], "x0");
    spec.x1 = parse_number(r[1], "x1");
    spec.y0 = parse_number(r[2], "y0");
    spec.y1 = parse_number(r[3], "y1");
  } else if (sim.boundary().present()) {
    const std::array<double, kWallCount> box = sim.boundary().bounds();
    spec.x0 = box[kLeft];
    spec.x1 = box[kRight];
    spec.y0 = box[kBottom];
    spec.y1 = box[kTop];
  } else {
    throw Error("no walls and no region: give 'region X0 X1 Y0 Y1'");
  }
  const long placed = create_random_sample(sim, spec);
  std::ostringstream os;
  os << "created " << placed << " particles";
  ctx.log.line(os.str());
}

void create_particles_command(Context& ctx, const Args& args) {
  require_args(args, 1, "create_particles random|single ...");
  if (args[0] == "single")
    create_single(ctx, args);
  else if (args[0] == "random")
    create_random(ctx, args);
  else
    throw Error("expected 'random' or 'single', got '" + args[0] + "'");
}

}  // namespace

void register_command_create_particles(Registry& registry) {
  registry.add({"create_particles", "create particles: one at a point, or a random sample",
                create_particles_command});
}

}  // namespace polydem::script

// shape NAME vertices x1 y1 x2 y2 ... [scale S] | shape NAME regular N radius R [aspect A]
// shape NAME random N radius R [elongation E] [angularity A] seed S
#include "core/shape.hpp"

#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace polydem::script {

namespace {

constexpr const char* kUsage =
    "shape NAME vertices x1 y1 ... [scale S] | shape NAME regular N radius R [aspect A] | shape "
    "NAME random N radius R [elongation E] [angularity A] seed S";

void shape_vertices(Context& ctx, const Args& args) {
  const std::string& name = args[0];
  const Keywords kw(args, 1, {{"vertices", kVariadic}, {"scale", 1}});
  const auto& words = kw.values("vertices");
  if (words.size() % 2 != 0) throw Error("shape " + name + ": vertices need x y pairs");
  std::vector<Vec2> vertices;
  for (std::size_t k = 0; k < words.size(); k += 2)
    vertices.push_back({parse_number(words[k], "x"), parse_number(words[k + 1], "y")});
  std::vector<std::string> warnings;
  Shape shape = make_shape(name, std::move(vertices), kw.number("scale", 1.0), &warnings);
  for (const auto& w : warnings) ctx.interpreter.warning(w);
  ctx.sim.add_shape(std::move(shape));
}

int vertex_count(const Args& args) {
  const long n = parse_integer(args[2], "N");
  if (n < kMinVertices || n > kMaxVertices)
    throw Error("shape " + args[0] + ": N must be " + std::to_string(kMinVertices) + " to " +
                std::to_string(kMaxVertices) + " vertices (got " + args[2] + ")");
  return static_cast<int>(n);
}

void shape_regular(Context& ctx, const Args& args) {
  require_args(args, 3, "shape NAME regular N radius R [aspect A]");
  const int n = vertex_count(args);
  const Keywords kw(args, 3, {{"radius", 1}, {"aspect", 1}});
  if (!kw.has("radius")) throw Error("shape " + args[0] + ": regular needs 'radius R'");
  ctx.sim.add_shape(
      make_regular_shape(args[0], n, kw.number("radius", 0.0), kw.number("aspect", 1.0)));
}

void shape_random(Context& ctx, const Args& args) {
  require_args(args, 3, "shape NAME random N radius R [elongation E] [angularity A] seed S");
  RandomShapeSpec spec;
  spec.vertices = vertex_count(args);
  const Keywords kw(args, 3, {{"radius", 1}, {"elongation", 1}, {"angularity", 1}, {"seed", 1}});
  for (const char* required : {"radius", "seed"})
    if (!kw.has(required))
      throw Error("shape " + args[0] + ": random needs '" + required + "': " + kUsage);
  spec.radius = kw.number("radius", 0.0);
  spec.elongation = kw.number("elongation", 1.0);
  spec.angularity = kw.number("angularity", 0.0);
  const long seed = kw.integer("seed", 0);
  if (seed < 1) throw Error("shape " + args[0] + ": seed must be a positive integer");
  spec.seed = static_cast<unsigned long long>(seed);
  ctx.sim.add_shape(make_random_shape(args[0], spec));
}

void shape_command(Context& ctx, const Args& args) {
  require_args(args, 2, kUsage);
  if (args[1] == "vertices")
    shape_vertices(ctx, args);
  else if (args[1] == "regular")
    shape_regular(ctx, args);
  else if (args[1] == "random")
    shape_random(ctx, args);
  else
    throw Error("expected 'vertices', 'regular' or 'random' after the shape name, got '" + args[1] +
                "'");
}

}  // namespace

void register_command_shape(Registry& registry) {
  registry.add({"shape", "define a convex polygon shape", shape_command});
}

}  // namespace polydem::script

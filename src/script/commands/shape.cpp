// shape NAME vertices x1 y1 x2 y2 ... [scale S] | shape NAME regular N radius R
#include "core/shape.hpp"

#include "script/args.hpp"
#include "script/interpreter.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace polydem::script {

namespace {
void shape_command(Context& ctx, const Args& args) {
  require_args(args, 2, "shape NAME vertices x1 y1 ... [scale S] | shape NAME regular N radius R");
  const std::string& name = args[0];
  if (args[1] == "vertices") {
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
  } else if (args[1] == "regular") {
    require_args(args, 3, "shape NAME regular N radius R");
    const long n = parse_integer(args[2], "N");
    const Keywords kw(args, 3, {{"radius", 1}});
    if (!kw.has("radius")) throw Error("shape " + name + ": regular needs 'radius R'");
    ctx.sim.add_shape(make_regular_shape(name, static_cast<int>(n), kw.number("radius", 0.0)));
  } else {
    throw Error("expected 'vertices' or 'regular' after the shape name, got '" + args[1] + "'");
  }
}
}  // namespace

void register_command_shape(Registry& registry) {
  registry.add({"shape", "define a convex polygon shape", shape_command});
}

}  // namespace polydem::script

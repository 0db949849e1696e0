// undrained constant_volume | undrained cylinder kw KW viscosity MU diameter D u0 U0 [remesh N]
//                                               [cavitation PV] [pipes uniform|throat]
#include <cmath>
#include <limits>
#include <sstream>

#include "script/args.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

constexpr const char* kUsage =
    "undrained constant_volume [u0 U0 cavitation PV] | undrained cylinder kw KW viscosity MU "
    "diameter D u0 U0 [remesh N] [cavitation PV] [pipes uniform|throat]";

PoreNetworkSettings parse_cylinder(const Args& args) {
  const Keywords kw(args, 1,
                    {{"kw", 1},
                     {"viscosity", 1},
                     {"diameter", 1},
                     {"u0", 1},
                     {"remesh", 1},
                     {"cavitation", 1},
                     {"pipes", 1}});
  for (const char* required : {"kw", "viscosity", "diameter", "u0"})
    if (!kw.has(required)) throw Error(std::string("'") + required + "' is required: " + kUsage);
  PoreNetworkSettings c;
  c.kw = kw.number("kw", 0.0);
  c.viscosity = kw.number("viscosity", 0.0);
  c.diameter = kw.number("diameter", 0.0);
  c.u0 = kw.number("u0", 0.0);
  c.remesh_every = kw.integer("remesh", c.remesh_every);
  if (kw.has("cavitation")) c.vapour_pressure = kw.number("cavitation", 0.0);
  const std::string pipes = kw.word("pipes", "uniform");
  if (pipes == "throat")
    c.pipes = PipeModel::kThroat;
  else if (pipes != "uniform")
    throw Error("pipes must be 'uniform' or 'throat', got '" + pipes + "'");
  // The water's ranges (fluid/pore_network.hpp), as restarts and the network check them; Kw up
  // to 100 times real water's (kMaxWaterBulkModulus says why; constant_volume is the stiff
  // limit).
  if (const SettingRange* bad = water_setting_out_of_range(c))
    throw Error(range_text(*bad) + ", got " + kw.word(bad->name, ""));
  if (c.remesh_every < 1) throw Error("remesh must be at least 1 step");
  const std::string amount = water_amount_problem(c.kw, c.u0, "u0");
  if (!amount.empty()) throw Error(amount);
  const std::string cavitation = cavitation_problem(c);
  if (!cavitation.empty()) throw Error(cavitation + ", got " + kw.word("cavitation", ""));
  return c;
}

void undrained_command(Context& ctx, const Args& args) {
  require_args(args, 1, kUsage);
  if (args[0] == "constant_volume") {
    // The water's back pressure and vapour pressure, which the constant-volume method needs only
    // for cavitation (sim/laboratory.hpp, ShearStage), kept with the water's other settings.
    const Keywords kw(args, 1, {{"u0", 1}, {"cavitation", 1}});
    if (kw.has("cavitation") != kw.has("u0"))
      throw Error(
          "cavitation PV and u0 U0 go together: the water cavitates at the absolute "
          "pressure PV, which u0 (the back pressure) puts on the scale of u");
    PoreNetworkSettings water = ctx.sim.lab().cylinder;
    water.vapour_pressure = -std::numeric_limits<double>::infinity();
    if (kw.has("u0")) {
      water.u0 = kw.number("u0", 0.0);
      water.vapour_pressure = kw.number("cavitation", 0.0);
      if (!kPorePressureRange.holds(water.u0))
        throw Error(range_text(kPorePressureRange) + ", got " + kw.word("u0", ""));
      const std::string cavitation = cavitation_problem(water);
      if (!cavitation.empty()) throw Error(cavitation + ", got " + kw.word("cavitation", ""));
      // The water's settings are one record (a restart keeps them with the last cylinder's kw).
      const std::string amount = water_amount_problem(water.kw, water.u0, "u0");
      if (!amount.empty()) throw Error(amount + " (the kw of the last undrained cylinder)");
    }
    set_drainage(ctx.sim, Drainage::ConstantVolume, water);
  } else if (args[0] == "cylinder") {
    set_drainage(ctx.sim, Drainage::Cylinder, parse_cylinder(args));
  } else {
    throw Error("expected 'constant_volume' or 'cylinder', got '" + args[0] + "'");
  }
}

}  // namespace

void register_command_undrained(Registry& registry) {
  registry.add({"undrained", "the next shear is undrained", undrained_command});
}

}  // namespace polydem::script

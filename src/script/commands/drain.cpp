// drain WALL pressure P | drain WALL none
#include <cmath>
#include <sstream>

#include "script/args.hpp"
#include "sim/pore_pressure.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem::script {

namespace {

constexpr const char* kUsage = "drain xlo|xhi|ylo|yhi pressure P | drain xlo|xhi|ylo|yhi none";

int wall_side(const std::string& word) {
  if (word == "xlo") return kLeft;
  if (word == "xhi") return kRight;
  if (word == "ylo") return kBottom;
  if (word == "yhi") return kTop;
  throw Error("expected a wall xlo, xhi, ylo or yhi, got '" + word + "'");
}

void drain_command(Context& ctx, const Args& args) {
  require_args(args, 2, kUsage);
  const int side = wall_side(args[0]);
  Drain drain;
  if (args[1] == "none") {
    require_at_most_args(args, 2, kUsage);
  } else if (args[1] == "pressure") {
    require_args(args, 3, kUsage);
    require_at_most_args(args, 3, kUsage);
    drain.open = true;
    drain.pressure = parse_number(args[2], "pressure");
    if (!kPorePressureRange.holds(drain.pressure)) {  // u0's range
      std::ostringstream os;
      os << "the reservoir pressure must be in [" << kPorePressureRange.lo << ", "
         << kPorePressureRange.hi << "] Pa, got " << args[2];
      throw Error(os.str());
    }
  } else {
    throw Error("expected 'pressure P' or 'none', got '" + args[1] + "': " + kUsage);
  }
  Simulation& sim = ctx.sim;
  PorePressure* water = sim.find_force<PorePressure>();
  if (water && drain.open) {  // the next shear's water is checked when it starts
    const std::string amount = water_amount_problem(water->network().settings().kw, drain.pressure,
                                                    "the reservoir pressure");
    if (!amount.empty()) throw Error(amount);
  }
  sim.lab().drains[side] = drain;
  if (water) water->set_drain(side, drain);  // at once in a running pore network
}

}  // namespace

void register_command_drain(Registry& registry) {
  registry.add({"drain", "a wall's pores exchange water with a reservoir", drain_command});
}

}  // namespace polydem::script
